// Monte Carlo views: the metric against each drawn parameter (served whole with the campaign's other figures,
// reports/figures/campaign_scatter.py); here only the toggle of its x axes between linear and log.

/** A button toggling the x axes of `div` between linear and log (offered when every value is positive). */
export function logAxisToggle(div, positive) {
  if (!positive) return null;
  let log = false;
  const button = document.createElement("button");
  button.type = "button";
  button.className = "link";
  button.dataset.action = "log-x";
  button.setAttribute("aria-pressed", "false");
  button.textContent = "log x axis";
  button.addEventListener("click", async () => {
    log = !log;
    const axes = Object.keys(div.layout || {}).filter((k) => /^xaxis\d*$/.test(k));
    await window.Plotly.relayout(div, Object.fromEntries(axes.map((k) => [`${k}.type`, log ? "log" : "linear"])));
    button.setAttribute("aria-pressed", String(log));
    button.textContent = log ? "linear x axis" : "log x axis";
  });
  return button;
}

/** Whether every drawn value of the scatter figure's x axes is positive (a log axis can show them). */
export function positiveX(figure) {
  return figure.data.length > 0 && figure.data.every((t) => t.x.every((v) => v > 0));
}
