// The HUD's and the menus' look, as one stylesheet per document (see injectStyles). Every selector sits under
// the `.ghostlight-ui` root, so nothing leaks into the embedding page; no fonts, images, animations
// or transitions (screenshots must be the same frame to frame).
//
// Sizes follow the container, not the page: the root is a size container and its children's lengths
// use `cqmin` (with a plain pixel fallback first for browsers without container units), so a
// 320×240 embed and a full-screen phone both read. (Container units on the container itself would
// measure the viewport.) Under 280×210 the HUD and menus go compact, down to 160×120.

const CSS = `
.ghostlight-ui {
  position: absolute; inset: 0; z-index: 5; overflow: hidden;
  pointer-events: none;
  container-type: size;
  font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif;
  font-size: 14px;
  line-height: 1.35; color: #e4dbff;
  -webkit-text-size-adjust: 100%; text-size-adjust: 100%;
}
.ghostlight-ui > * { font-size: 14px; font-size: clamp(11px, 3.6cqmin, 19px); }
/* The game's focus ring, for keyboard users: the canvas takes the keys, the overlay (before it) draws the ring. */
.ghostlight-ui:has(~ .ghostlight-canvas:focus-visible) { outline: 2px solid #d7c2ff; outline-offset: -2px; }
.ghostlight-ui *, .ghostlight-ui *::before, .ghostlight-ui *::after { box-sizing: border-box; }
.ghostlight-ui [hidden] { display: none !important; }
.ghostlight-ui .ghostlight-hud {
  position: absolute; top: 0; left: 0; right: 0;
  display: flex; flex-wrap: wrap; align-items: baseline; justify-content: space-between;
  gap: 0.15em 1em;
  padding: 0.45em 0.8em 0.9em;
  padding-top: max(0.45em, env(safe-area-inset-top));
  background: linear-gradient(to bottom, rgba(6, 3, 12, 0.72), rgba(6, 3, 12, 0));
  pointer-events: none; user-select: none; -webkit-user-select: none;
  font-variant-numeric: tabular-nums; white-space: nowrap;
  text-shadow: 0 0 0.5em rgba(170, 130, 255, 0.55);
}
.ghostlight-ui .ghostlight-hud-item { display: inline-flex; align-items: baseline; gap: 0.4em; }
.ghostlight-ui .ghostlight-hud-label {
  font-size: 0.72em; letter-spacing: 0.08em; text-transform: uppercase; color: #a99bd0;
}
.ghostlight-ui .ghostlight-hud-value { font-weight: 600; color: #f1ebff; }
.ghostlight-ui [data-hud="lives"] { color: #d9a8ff; letter-spacing: 0.08em; }
.ghostlight-ui [data-hud="level"] { overflow: hidden; text-overflow: ellipsis; max-width: 60cqw; }
.ghostlight-ui .ghostlight-menu {
  position: absolute; inset: 0;
  display: flex; align-items: center; justify-content: center;
  padding: 0.5em;
  background: rgba(4, 2, 9, 0.62);
  pointer-events: auto; outline: none;
}
.ghostlight-ui .ghostlight-menu-panel {
  width: 26em; max-width: 100%; max-height: 100%; overflow: auto;
  padding: 1em 1.25em; border-radius: 0.7em;
  background: rgba(13, 9, 22, 0.9);
  border: 1px solid rgba(176, 148, 255, 0.28);
  box-shadow: 0 0 2.5em rgba(120, 80, 220, 0.25), inset 0 0 1.2em rgba(120, 80, 220, 0.08);
  text-align: center;
}
.ghostlight-ui .ghostlight-menu-title {
  margin: 0 0 0.35em; font-size: 1.6em; font-weight: 700; line-height: 1.15; letter-spacing: 0.04em;
  color: #f4efff;
  text-shadow: 0 0 0.35em rgba(196, 160, 255, 0.9), 0 0 1.1em rgba(140, 96, 255, 0.6);
}
.ghostlight-ui [data-screen="title"] .ghostlight-menu-title { font-size: 2.1em; letter-spacing: 0.08em; }
.ghostlight-ui .ghostlight-menu-text { margin: 0.35em 0; color: #cfc3f2; }
.ghostlight-ui .ghostlight-menu-story { font-style: italic; color: #bfb1e8; }
.ghostlight-ui .ghostlight-menu-score { font-size: 1.25em; color: #f4efff; font-variant-numeric: tabular-nums; }
.ghostlight-ui [data-menu="score"] { font-weight: 700; }
.ghostlight-ui .ghostlight-menu-controls {
  margin: 0.55em 0; padding: 0; list-style: none;
  display: grid; grid-template-columns: max-content 1fr; gap: 0.1em 0.8em;
  text-align: left; font-size: 0.85em; color: #b9acdf;
}
.ghostlight-ui .ghostlight-menu-controls dt { font-weight: 600; color: #e4dbff; white-space: nowrap; }
.ghostlight-ui .ghostlight-menu-controls dd { margin: 0; }
.ghostlight-ui .ghostlight-menu-buttons {
  display: flex; flex-wrap: wrap; justify-content: center; gap: 0.5em; margin-top: 0.8em;
}
.ghostlight-ui .ghostlight-menu button {
  font: inherit; font-weight: 600; color: #f1ebff; cursor: pointer;
  min-width: 7em; min-height: 2.2em; padding: 0.35em 1.1em; border-radius: 0.45em;
  background: rgba(64, 44, 110, 0.75); border: 1px solid rgba(190, 160, 255, 0.45);
  touch-action: manipulation;
}
.ghostlight-ui .ghostlight-menu button:hover { background: rgba(88, 62, 150, 0.85); }
@media (pointer: coarse) {
  .ghostlight-ui .ghostlight-menu button { min-height: max(2.2em, 44px); }
}
.ghostlight-ui .ghostlight-menu button:focus { outline: none; }
.ghostlight-ui .ghostlight-menu button:focus-visible,
.ghostlight-ui .ghostlight-menu input:focus-visible,
.ghostlight-ui .ghostlight-menu select:focus-visible {
  outline: 2px solid #d7c2ff; outline-offset: 2px;
  box-shadow: 0 0 0.8em rgba(190, 150, 255, 0.7);
}
.ghostlight-ui .ghostlight-settings { display: grid; gap: 0.55em; margin: 0.4em 0; text-align: left; }
.ghostlight-ui .ghostlight-setting {
  display: grid; grid-template-columns: 6.5em 1fr auto; align-items: center; gap: 0.6em;
}
.ghostlight-ui .ghostlight-setting-name { color: #cfc3f2; }
.ghostlight-ui .ghostlight-setting-value { min-width: 3em; text-align: right; font-variant-numeric: tabular-nums; }
.ghostlight-ui .ghostlight-menu input[type="range"] { width: 100%; margin: 0; accent-color: #a98bff; }
.ghostlight-ui .ghostlight-menu input[type="checkbox"] {
  width: 1.1em; height: 1.1em; margin: 0; justify-self: start; accent-color: #a98bff;
}
.ghostlight-ui .ghostlight-menu select {
  font: inherit; width: 100%; min-width: 0; padding: 0.2em 0.3em; border-radius: 0.35em;
  color: #f1ebff; background: #1c1430; border: 1px solid rgba(190, 160, 255, 0.45);
}
.ghostlight-ui .ghostlight-setting-note { margin: 0; font-size: 0.8em; color: #a99bd0; }
@container (max-height: 239px) {
  .ghostlight-ui [data-screen="title"] .ghostlight-menu-controls { display: none; }
}
@container (max-width: 279px) or (max-height: 209px) {
  .ghostlight-ui .ghostlight-hud { flex-wrap: nowrap; padding: 0.2em 0.45em 0.5em; }
  .ghostlight-ui .ghostlight-hud-label,
  .ghostlight-ui [data-hud-item="level"],
  .ghostlight-ui [data-hud-item="pellets"] { display: none; }
  .ghostlight-ui .ghostlight-menu { padding: 0.2em; }
  .ghostlight-ui .ghostlight-menu-panel { padding: 0.35em 0.5em; border-radius: 0.4em; }
  .ghostlight-ui .ghostlight-menu-title,
  .ghostlight-ui [data-screen="title"] .ghostlight-menu-title { font-size: 1.3em; letter-spacing: 0.03em; margin-bottom: 0.15em; }
  .ghostlight-ui .ghostlight-menu-story,
  .ghostlight-ui .ghostlight-menu-controls,
  .ghostlight-ui .ghostlight-setting-note { display: none; }
  .ghostlight-ui .ghostlight-menu-text { margin: 0.15em 0; }
  .ghostlight-ui .ghostlight-menu-buttons { gap: 0.25em; margin-top: 0.3em; }
  .ghostlight-ui .ghostlight-menu button { min-width: 0; min-height: 1.7em; padding: 0.15em 0.55em; }
  .ghostlight-ui .ghostlight-settings { gap: 0.25em; margin: 0.2em 0; }
  .ghostlight-ui .ghostlight-setting { grid-template-columns: 4.5em 1fr auto; gap: 0.3em; }
}
`;

/** The page's CSP nonce, where it publishes one (Vite's `html.cspNonce` meta, or a nonced script). */
function pageNonce(doc: Document): string {
  const meta = doc.querySelector<HTMLMetaElement>('meta[property="csp-nonce"]');
  const fromMeta = meta?.nonce || meta?.getAttribute('nonce') || meta?.content;
  if (fromMeta) return fromMeta;
  return doc.querySelector<HTMLElement>('script[nonce], style[nonce]')?.nonce ?? '';
}

interface StyleHold {
  release(): void;
}

/**
 * Under a strict style-src (no 'unsafe-inline', no nonce) the browser refuses an inline <style>;
 * a constructed sheet adopted by the document is CSSOM and allowed, so the look survives either way.
 */
const adopted = new WeakMap<Document | ShadowRoot, { sheet: CSSStyleSheet; users: number }>();

function adoptSheet(scope: Document | ShadowRoot): StyleHold | null {
  if (typeof CSSStyleSheet === 'undefined' || !('adoptedStyleSheets' in scope)) return null;
  let entry = adopted.get(scope);
  if (!entry) {
    let sheet: CSSStyleSheet;
    try {
      sheet = new CSSStyleSheet();
      sheet.replaceSync(CSS);
    } catch {
      return null;
    }
    scope.adoptedStyleSheets = [...scope.adoptedStyleSheets, sheet];
    entry = { sheet, users: 0 };
    adopted.set(scope, entry);
  }
  entry.users += 1;
  const held = entry;
  return {
    release() {
      held.users -= 1;
      if (held.users > 0) return;
      scope.adoptedStyleSheets = scope.adoptedStyleSheets.filter((sheet) => sheet !== held.sheet);
      adopted.delete(scope);
    },
  };
}

/** How many UIs share each container's style element. */
const shared = new WeakMap<HTMLElement, { style: HTMLStyleElement; fallback: StyleHold | null; users: number }>();

/**
 * Gives `container`'s document (or shadow root) the stylesheet, once however many UIs it holds;
 * returns its release. A constructed sheet first: it is CSSOM, which no style-src policy blocks,
 * so a strict CSP reports no violation. A <style> element (with the page's nonce) only where the
 * browser cannot adopt sheets.
 */
export function injectStyles(container: HTMLElement): () => void {
  const root = container.getRootNode();
  const adoptedHold = adoptSheet(root instanceof ShadowRoot ? root : container.ownerDocument);
  if (adoptedHold) {
    let released = false;
    return () => {
      if (released) return;
      released = true;
      adoptedHold.release();
    };
  }
  let entry = shared.get(container);
  if (!entry || !entry.style.isConnected) {
    const style = document.createElement('style');
    style.setAttribute('data-ghostlight-ui-style', '');
    const nonce = pageNonce(container.ownerDocument);
    if (nonce) style.nonce = nonce;
    style.textContent = CSS;
    container.append(style);
    entry = { style, fallback: null, users: 0 };
    shared.set(container, entry);
  }
  entry.users += 1;
  const held = entry;
  let released = false;
  return () => {
    if (released) return;
    released = true;
    held.users -= 1;
    if (held.users === 0) {
      held.style.remove();
      held.fallback?.release();
      if (shared.get(container) === held) shared.delete(container);
    }
  };
}
