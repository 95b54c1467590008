// Collects what the sandboxed game reports, for the test to read.

export {};

declare global {
  interface Window {
    sandboxMessages?: unknown[];
  }
}

window.sandboxMessages = [];
window.addEventListener('message', (event) => window.sandboxMessages!.push(event.data));
