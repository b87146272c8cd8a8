// The top bar's "Log out": shown for a dashboard session (not with auth off, nor for a bearer token); it ends
// the session on the server (POST /api/logout) and returns to the login page.

const button = document.getElementById("logout");

async function showLogout() {
  const response = await fetch("/api/session", { headers: { Accept: "application/json" } });
  if (!response.ok) return;
  const who = await response.json();
  if (!who.session) return;
  button.textContent = `Log out ${who.name}`;
  button.hidden = false;
}

button.addEventListener("click", async () => {
  await fetch("/api/logout", { method: "POST" });
  location.assign("/login");
});

showLogout();
