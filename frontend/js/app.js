// The dashboard's shell: client-side navigation between views and the service status in the top bar.

import { get } from "./api.js";
import { controllerCatalog } from "./catalog.js";
import { h, notice, replace } from "./dom.js";
import { match } from "./routes.js";
import "./nav_toggle.js";

const root = document.getElementById("view");
let stopCurrent = null;
let generation = 0;

export function navigate(href, { replace: replaceEntry = false } = {}) {
  const url = new URL(href, location.origin);
  if (replaceEntry) history.replaceState(null, "", url);
  else history.pushState(null, "", url);
  show();
}

async function show() {
  const current = ++generation;
  if (typeof stopCurrent === "function") {
    try {
      stopCurrent();
    } catch (err) {
      console.error(err);
    }
  }
  stopCurrent = null;
  const found = match(location.pathname);
  markSection(found ? found.route.section : null);
  if (!found) {
    document.title = "wmrlab · not found";
    replace(root, notice("error", `No view at ${location.pathname}.`), h("p", {}, h("a", { href: "/runs", "data-nav": true }, "Go to the runs")));
    return;
  }
  const view = h("div", { class: "view" });
  replace(root, view);
  try {
    // Labels and colours of the controllers come from the service's registry; without it, names stand in.
    const [module] = await Promise.all([found.route.load(), controllerCatalog().catch(() => null)]);
    if (current !== generation) return;
    const query = new URLSearchParams(location.search);
    const stop = await module.render(view, { params: found.params, query, navigate, markSection, isCurrent: () => current === generation });
    if (current !== generation) {
      if (typeof stop === "function") stop();
      return;
    }
    stopCurrent = stop;
  } catch (err) {
    if (current !== generation) return;
    console.error(err);
    replace(view, notice("error", err.message || String(err)));
  }
}

/** Highlight the navigation item of `section` (aria-current for assistive technology); views whose section
 * depends on their data (a campaign's job) call it again once they know. */
export function markSection(section) {
  for (const a of document.querySelectorAll(".mainnav a")) {
    const current = a.dataset.section === section;
    a.classList.toggle("active", current);
    if (current) a.setAttribute("aria-current", "page");
    else a.removeAttribute("aria-current");
  }
}

document.addEventListener("click", (event) => {
  if (event.defaultPrevented || event.button !== 0 || event.metaKey || event.ctrlKey || event.shiftKey || event.altKey) return;
  const a = event.target.closest("a[data-nav]");
  if (!a || a.target === "_blank") return;
  const url = new URL(a.href, location.origin);
  if (url.origin !== location.origin) return;
  event.preventDefault();
  navigate(url.pathname + url.search + url.hash);
});

window.addEventListener("popstate", show);

async function health() {
  const box = document.getElementById("health");
  try {
    const status = await get("/health");
    const jobs = status.jobs || {};
    const busy = ["running", "queued"].filter((s) => jobs[s]).map((s) => `${jobs[s]} ${s}`).join(", ");
    replace(box, h("span", { class: "dot dot-ok" }), ` service ${status.status}${busy ? ` · ${busy}` : ""}`);
    box.title = `wmrlab ${status.version} · model ${status.model_version} · ${status.database} · ${status.executor || "no local workers"}`;
  } catch (err) {
    replace(box, h("span", { class: "dot dot-bad" }), " service unreachable");
    box.title = err.message;
  }
}

show();
health();
setInterval(health, 5000);
