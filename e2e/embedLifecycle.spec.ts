// destroy() gives everything back: after 50 mount/destroy cycles in one page (real-time games,
// so the animation-frame loop runs too), the live WebGL contexts, event listeners, GL objects,
// pending animation frames and resize observers are back where they started. The page's own
// functions are wrapped before anything loads, to count what is taken and what is given back.

import { expect, test } from '@playwright/test';
import { countAnimationFrames } from './support/animationFrames';
import { countGlObjects } from './support/glObjectCounts';

interface Counts {
  contexts: number;
  listeners: number;
  glObjects: number;
  animationFrames: number;
  observers: number;
}

declare global {
  interface Window {
    ghostlightCounts?: () => Counts;
  }
}

test.beforeEach(async ({ page }) => {
  // GL objects: created minus deleted, over every kind (e2e/support/glObjectCounts.ts).
  await countGlObjects(page);
  await countAnimationFrames(page);
  await page.addInitScript(() => {
    // Listeners: keyed by target, type, function and capture, as the browser keys them.
    const live = new Map<EventTarget, Set<string>>();
    const ids = new WeakMap<object, number>();
    let nextId = 1;
    const idOf = (value: object): number => {
      if (!ids.has(value)) ids.set(value, nextId++);
      return ids.get(value)!;
    };
    const key = (type: string, listener: unknown, options: unknown): string => {
      const capture = typeof options === 'boolean' ? options : Boolean((options as { capture?: boolean } | undefined)?.capture);
      return `${type} ${listener && typeof listener === 'object' || typeof listener === 'function' ? idOf(listener as object) : 0} ${capture}`;
    };
    const add = EventTarget.prototype.addEventListener;
    const remove = EventTarget.prototype.removeEventListener;
    EventTarget.prototype.addEventListener = function (type: string, listener: EventListenerOrEventListenerObject | null, options?: boolean | AddEventListenerOptions) {
      if (!live.has(this)) live.set(this, new Set());
      live.get(this)!.add(key(type, listener, options));
      return add.call(this, type, listener, options);
    };
    EventTarget.prototype.removeEventListener = function (type: string, listener: EventListenerOrEventListenerObject | null, options?: boolean | EventListenerOptions) {
      live.get(this)?.delete(key(type, listener, options));
      return remove.call(this, type, listener, options);
    };

    // WebGL contexts: live from creation until lost (destroy loses its context on purpose).
    let contexts = 0;
    const seen = new WeakSet<object>();
    // The games' context is an OffscreenCanvas's, where the browser has them.
    for (const prototype of [HTMLCanvasElement.prototype, OffscreenCanvas.prototype] as { getContext: (...args: unknown[]) => unknown }[]) {
      const getContext = prototype.getContext;
      prototype.getContext = function (this: EventTarget, type: unknown, ...rest: unknown[]) {
        const context = getContext.call(this, type, ...rest);
        if (type === 'webgl2' && context && !seen.has(context)) {
          seen.add(context);
          contexts++;
          add.call(this, 'webglcontextlost', () => contexts--);
        }
        return context;
      };
    }

    // Resize observers observing something.
    let observers = 0;
    const observe = ResizeObserver.prototype.observe;
    const disconnect = ResizeObserver.prototype.disconnect;
    const observing = new WeakSet<ResizeObserver>();
    ResizeObserver.prototype.observe = function (this: ResizeObserver, ...args: Parameters<ResizeObserver['observe']>) {
      if (!observing.has(this)) {
        observing.add(this);
        observers++;
      }
      return observe.apply(this, args);
    };
    ResizeObserver.prototype.disconnect = function (this: ResizeObserver) {
      if (observing.delete(this)) observers--;
      return disconnect.call(this);
    };

    window.ghostlightCounts = () => ({
      contexts,
      listeners: [...live.values()].reduce((sum, set) => sum + set.size, 0),
      glObjects: Object.values(window.liveGlObjects!()).reduce((sum, count) => sum + count, 0),
      // Animation frames asked for and not yet run or cancelled (support/animationFrames.ts).
      animationFrames: window.animationFrames!.pending,
      observers,
    });
  });
});

test('50 mount/destroy cycles leave no context, listener, GL object, frame or observer behind', async ({ page }) => {
  // A cycle takes seconds on a loaded machine: 50 of them need more than the default timeout.
  test.setTimeout(600_000);
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  const result = await page.evaluate(async () => {
    const box = document.getElementById('one')!;
    const { mount } = window.GhostlightEmbed!;
    const before = window.ghostlightCounts!();
    let whileRunning: Counts | null = null;
    for (let cycle = 0; cycle < 50; cycle++) {
      const game = mount(box, { skipTitle: true, level: 'level1', seed: cycle, storage: null });
      await game.ready;
      // Let the real-time loop run a few frames before tearing down.
      await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
      if (cycle === 0) whileRunning = window.ghostlightCounts!();
      game.destroy();
    }
    // Context loss is reported asynchronously: wait until the browser has let the contexts go (a
    // busy machine takes longer), then compare every count below; a context never let go shows
    // there as a count, after a minute's wait.
    const giveUpAt = performance.now() + 60_000;
    while (window.ghostlightCounts!().contexts > before.contexts && performance.now() < giveUpAt) await new Promise((resolve) => setTimeout(resolve, 50));
    return { before, whileRunning: whileRunning!, after: window.ghostlightCounts!(), children: box.childElementCount };
  });
  console.log(`before ${JSON.stringify(result.before)}; one game running ${JSON.stringify(result.whileRunning)}; after 50 cycles ${JSON.stringify(result.after)}`);
  // A running game does hold each kind of thing, so the counts below are not trivially zero.
  expect(result.whileRunning.contexts).toBe(result.before.contexts + 1);
  expect(result.whileRunning.listeners).toBeGreaterThan(result.before.listeners);
  expect(result.whileRunning.glObjects).toBeGreaterThan(result.before.glObjects);
  expect(result.whileRunning.animationFrames).toBeGreaterThan(0);
  expect(result.whileRunning.observers).toBeGreaterThan(result.before.observers);
  expect(result.after).toEqual(result.before);
  expect(result.children).toBe(0);
});
