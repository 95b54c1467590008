// Counts gl.linkProgram calls on every WebGL2 context of the page, so that the benchmark can tell
// how often a renderer builds shader programs (three.js when its light count changes; Ghostlight
// never after start-up). Self-contained on purpose: the Ghostlight driver hands this very function
// to page.addInitScript (it must run before the page creates its context, and is serialised without
// its module), and the three.js page calls it before creating its renderer.

declare global {
  interface Window {
    /** linkProgram calls since the page started, on all its WebGL2 contexts. */
    __benchProgramLinks?: number;
  }
}

/** Wraps WebGL2RenderingContext.prototype.linkProgram once per page; returns nothing. */
export function installLinkCounter(): void {
  // Installed once, whoever asks first: a second wrapper would count every link twice.
  if (window.__benchProgramLinks !== undefined) return;
  window.__benchProgramLinks = 0;
  const original = WebGL2RenderingContext.prototype.linkProgram;
  WebGL2RenderingContext.prototype.linkProgram = function linkProgram(this: WebGL2RenderingContext, program: WebGLProgram): void {
    window.__benchProgramLinks = (window.__benchProgramLinks ?? 0) + 1;
    original.call(this, program);
  };
}

/** The count so far (0 before installLinkCounter). */
export function programLinks(): number {
  return window.__benchProgramLinks ?? 0;
}
