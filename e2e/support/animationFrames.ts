// Animation frames in a page: requestAnimationFrame and cancelAnimationFrame wrapped before
// anything in the page loads, so that a test reads how many callbacks ran and how many requests
// are still pending (a running loop always holds one). Read in the page as window.animationFrames.

import type { Page } from '@playwright/test';

declare global {
  interface Window {
    animationFrames?: { callbacks: number; readonly pending: number };
  }
}

export async function countAnimationFrames(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const pending = new Set<number>();
    const counts = {
      callbacks: 0,
      get pending() {
        return pending.size;
      },
    };
    window.animationFrames = counts;
    const request = window.requestAnimationFrame.bind(window);
    const cancel = window.cancelAnimationFrame.bind(window);
    window.requestAnimationFrame = (callback) => {
      const id = request((time) => {
        pending.delete(id);
        counts.callbacks++;
        callback(time);
      });
      pending.add(id);
      return id;
    };
    window.cancelAnimationFrame = (id) => {
      pending.delete(id);
      cancel(id);
    };
  });
}
