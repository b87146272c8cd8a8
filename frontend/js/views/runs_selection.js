// The ticked runs, kept across pages, filters and reloads of this tab (sessionStorage): the compare button, the
// bulk actions and the "n selected · clear" line read it.

const STORAGE_KEY = "wmrlab.runs.selected";

export class RunSelection {
  constructor() {
    this.listeners = [];
    let stored = [];
    try {
      stored = JSON.parse(sessionStorage.getItem(STORAGE_KEY) || "[]");
    } catch {
      stored = [];
    }
    this.ids = new Set((Array.isArray(stored) ? stored : []).filter((i) => Number.isInteger(i) && i > 0));
  }

  has(id) {
    return this.ids.has(id);
  }

  get size() {
    return this.ids.size;
  }

  /** The ticked ids, in ascending order. */
  sorted() {
    return [...this.ids].sort((a, b) => a - b);
  }

  set(id, ticked) {
    this.setMany([id], ticked);
  }

  setMany(ids, ticked) {
    for (const id of ids) {
      if (ticked) this.ids.add(id);
      else this.ids.delete(id);
    }
    this.changed();
  }

  drop(ids) {
    this.setMany(ids, false);
  }

  clear() {
    this.ids.clear();
    this.changed();
  }

  onChange(listener) {
    this.listeners.push(listener);
  }

  changed() {
    sessionStorage.setItem(STORAGE_KEY, JSON.stringify(this.sorted()));
    for (const listener of this.listeners) listener(this);
  }
}
