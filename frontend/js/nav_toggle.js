// On a narrow screen the navigation collapses behind the Menu button of the top bar; picking a view closes it.

const bar = document.querySelector(".topbar");
const button = document.getElementById("nav-toggle");
const nav = document.getElementById("mainnav");

function setOpen(open) {
  bar.classList.toggle("nav-open", open);
  button.setAttribute("aria-expanded", String(open));
}

if (bar && button && nav) {
  button.addEventListener("click", () => setOpen(!bar.classList.contains("nav-open")));
  nav.addEventListener("click", (event) => {
    if (event.target.closest("a")) setOpen(false);
  });
  window.addEventListener("popstate", () => setOpen(false));
}
