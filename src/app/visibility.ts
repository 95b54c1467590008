// Whether a game can be seen: its container in the viewport (an IntersectionObserver) and its tab
// shown (the Page Visibility API). A game that cannot be seen draws nothing and runs no loop.

export interface Visibility {
  /** The container intersects the viewport (true until the observer first reports). */
  onScreen: boolean;
  /** The tab is shown. */
  tabShown: boolean;
}

export const isSeen = (visibility: Visibility): boolean => visibility.onScreen && visibility.tabShown;

/**
 * Calls `changed` whenever either half changes, with the new state; returns the function that
 * stops watching. Where the browser has no IntersectionObserver the container counts as on screen.
 */
export function watchVisibility(container: HTMLElement, changed: (visibility: Visibility) => void): { readonly current: Visibility; stop(): void } {
  const current: Visibility = { onScreen: true, tabShown: !document.hidden };
  const update = (onScreen: boolean, tabShown: boolean): void => {
    if (onScreen === current.onScreen && tabShown === current.tabShown) return;
    current.onScreen = onScreen;
    current.tabShown = tabShown;
    changed({ ...current });
  };
  const onTab = (): void => update(current.onScreen, !document.hidden);
  document.addEventListener('visibilitychange', onTab);
  const observer = typeof IntersectionObserver === 'undefined'
    ? null
    : new IntersectionObserver((entries) => {
      // The last entry is the latest state; an observer of one element reports only that element.
      const entry = entries[entries.length - 1];
      if (entry) update(entry.isIntersecting, current.tabShown);
    });
  observer?.observe(container);
  return {
    current,
    stop() {
      document.removeEventListener('visibilitychange', onTab);
      observer?.disconnect();
    },
  };
}

/**
 * Resolves once the container comes within `margin` of the viewport (at once where there is no
 * IntersectionObserver). cancel() stops watching and resolves it too, so a waiter always goes on.
 */
export function whenNearViewport(container: HTMLElement, margin: string): { readonly reached: Promise<void>; cancel(): void } {
  if (typeof IntersectionObserver === 'undefined') return { reached: Promise.resolve(), cancel() {} };
  let finish = (): void => {};
  const reached = new Promise<void>((resolve) => {
    finish = resolve;
  });
  const observer = new IntersectionObserver((entries) => {
    if (entries.some((entry) => entry.isIntersecting)) stop();
  }, { rootMargin: margin });
  const stop = (): void => {
    observer.disconnect();
    finish();
  };
  observer.observe(container);
  return { reached, cancel: stop };
}
