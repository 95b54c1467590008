// <ghostlight-game> in a page: two elements on e2e/pages/element.html, each its own deterministic
// 160×120 game of a tiny inline level (three pellets left of the player). Events arrive as DOM
// CustomEvents, quality applies live, other attributes remount once, a bad attribute is an `error`
// event and nothing more, and removing the element destroys its game.

import { expect, test, type Page } from '@playwright/test';
import type { GhostlightGameElement } from '../src/embed/element';

async function openElementPage(page: Page): Promise<string[]> {
  const problems: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console.error: ${message.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('requestfailed', (request) => problems.push(`request failed: ${request.url()}`));
  page.on('response', (response) => {
    if (response.status() >= 400) problems.push(`HTTP ${response.status()}: ${response.url()}`);
  });
  await page.setViewportSize({ width: 480, height: 320 });
  await page.goto('/e2e/pages/element.html');
  await page.waitForFunction(() => document.body.dataset.elementPage === 'loaded');
  await page.evaluate(async () => {
    const [one, two] = ['one', 'two'].map((id) => document.getElementById(id) as GhostlightGameElement);
    await Promise.all([one!.ready, two!.ready]);
  });
  return problems;
}

test('two elements become ready independently, each with its own canvas and options', async ({ page }) => {
  const problems = await openElementPage(page);
  const result = await page.evaluate(() => {
    const [one, two] = ['one', 'two'].map((id) => document.getElementById(id) as GhostlightGameElement) as [GhostlightGameElement, GhostlightGameElement];
    const canvasOne = one.shadowRoot!.querySelector('canvas');
    const canvasTwo = two.shadowRoot!.querySelector('canvas');
    const before = two.state();
    one.hold('ArrowLeft');
    one.step(12);
    one.release('ArrowLeft');
    return {
      defined: customElements.get('ghostlight-game') === one.constructor,
      upgradedLevel: one.level?.includes('Element Tiny') ?? false,
      levelIsAttribute: one.getAttribute('level')?.includes('Element Tiny') ?? false,
      seeds: [one.seed, two.seed],
      flags: [one.deterministic, one.skipTitle, one.size, one.quality, one.controls],
      display: getComputedStyle(one).display,
      canvases: [canvasOne !== null, canvasTwo !== null, canvasOne !== canvasTwo, canvasOne === one.game?.canvas],
      bufferSize: [canvasOne?.width, canvasOne?.height],
      oneMoved: one.state().playerPosition.x < -0.5,
      twoUntouched: JSON.stringify(two.state()) === JSON.stringify(before),
      screens: [one.state().screen, two.state().screen],
    };
  });
  expect(result).toEqual({
    defined: true,
    upgradedLevel: true,
    levelIsAttribute: true,
    seeds: [11, 22],
    flags: [true, true, { width: 160, height: 120 }, null, true],
    display: 'block',
    canvases: [true, true, true, true],
    bufferSize: [160, 120], // 160×120 at the default quality (high, 100 %)
    oneMoved: true,
    twoUntouched: true,
    screens: ['playing', 'playing'],
  });
  expect(problems).toEqual([]);
});

test('game events arrive as bubbling, composed CustomEvents on their own element', async ({ page }) => {
  const problems = await openElementPage(page);
  const result = await page.evaluate(() => {
    const [one, two] = ['one', 'two'].map((id) => document.getElementById(id) as GhostlightGameElement) as [GhostlightGameElement, GhostlightGameElement];
    const seen: { on: string; type: string; custom: boolean; bubbles: boolean; composed: boolean; detail: unknown }[] = [];
    const record = (on: string) => (event: Event) =>
      seen.push({
        on,
        type: event.type,
        custom: event instanceof CustomEvent,
        bubbles: event.bubbles,
        composed: event.composed,
        detail: (event as CustomEvent).detail,
      });
    one.addEventListener('score', record('one'));
    two.addEventListener('score', record('two'));
    document.addEventListener('score', (event) => seen.push({ on: 'document', type: event.type, custom: true, bubbles: true, composed: true, detail: (event.target as Element).id }));
    // Typed for TS users: event.detail is GhostlightEventMap['score'].
    let typedPoints = 0;
    one.addEventListener('score', (event) => {
      typedPoints += event.detail.points;
    });
    one.press('ArrowLeft');
    one.step(20);
    return { seen, typedPoints, score: one.state().score, otherScore: two.state().score };
  });
  expect(result.score).toBeGreaterThan(0);
  expect(result.otherScore).toBe(0);
  const fromOne = result.seen.filter((event) => event.on === 'one');
  expect(fromOne.length).toBeGreaterThan(0);
  expect(fromOne[0]).toEqual({ on: 'one', type: 'score', custom: true, bubbles: true, composed: true, detail: { score: expect.any(Number), points: expect.any(Number) } });
  expect(fromOne.at(-1)!.detail).toEqual({ score: result.score, points: expect.any(Number) });
  expect(result.typedPoints).toBe(result.score);
  expect(result.seen.filter((event) => event.on === 'two')).toEqual([]);
  expect(result.seen.filter((event) => event.on === 'document').map((event) => event.detail)).toEqual(fromOne.map(() => 'one'));
  expect(problems).toEqual([]);
});

test('quality and muted apply to the running game; other attributes remount it once', async ({ page }) => {
  const problems = await openElementPage(page);
  const result = await page.evaluate(async () => {
    const one = document.getElementById('one') as GhostlightGameElement;
    const added: string[] = [];
    new MutationObserver((records) => {
      for (const record of records) for (const node of record.addedNodes) added.push(node.nodeName);
    }).observe(one.shadowRoot!.querySelector('.ghostlight-stage')!, { childList: true });
    const gameBefore = one.game!;
    const canvasBefore = one.shadowRoot!.querySelector('canvas')!;
    one.hold('ArrowLeft');
    one.step(12);
    one.release('ArrowLeft');
    const movedX = one.state().playerPosition.x;
    const pelletsLeft = one.state().pelletsLeft;

    one.quality = 'low';
    one.muted = true;
    await Promise.resolve();
    const live = {
      sameGame: one.game === gameBefore,
      sameCanvas: one.shadowRoot!.querySelector('canvas') === canvasBefore,
      attribute: one.getAttribute('quality'),
      bufferSize: [canvasBefore.width, canvasBefore.height],
      // Not started over: the pellets eaten stay eaten (a new game has all three).
      keptProgress: one.state().pelletsLeft === pelletsLeft && pelletsLeft < 3,
      mutedAttribute: one.getAttribute('muted'),
    };

    // Three attributes in a row: one new game, not three.
    one.seed = 33;
    one.fixedStep = 1 / 30;
    one.setAttribute('max-pixel-ratio', '1');
    const gameAfter = one.game!;
    await gameAfter.ready;
    const canvases = one.shadowRoot!.querySelectorAll('canvas');
    return {
      live,
      remount: {
        newGame: gameAfter !== gameBefore,
        oldDestroyed: gameBefore.destroyed,
        oldCanvasGone: !canvasBefore.isConnected,
        canvasCount: canvases.length,
        canvasesAdded: added.filter((name) => name === 'CANVAS').length,
        seed: one.seed,
        quality: one.quality,
        bufferSize: [canvases[0]!.width, canvases[0]!.height],
        startedOver: one.state().playerPosition.x !== movedX,
      },
    };
  });
  expect(result.live).toEqual({
    sameGame: true,
    sameCanvas: true,
    attribute: 'low',
    bufferSize: [80, 60],
    keptProgress: true,
    mutedAttribute: '',
  });
  expect(result.remount).toEqual({
    newGame: true,
    oldDestroyed: true,
    oldCanvasGone: true,
    canvasCount: 1,
    canvasesAdded: 1,
    seed: 33,
    quality: 'low', // the new game is mounted with the attribute as it is now
    bufferSize: [80, 60],
    startedOver: true,
  });
  expect(problems).toEqual([]);
});

test('a bad attribute fires error with the message, and nothing else breaks', async ({ page }) => {
  const problems = await openElementPage(page);
  const result = await page.evaluate(async () => {
    const [one, two] = ['one', 'two'].map((id) => document.getElementById(id) as GhostlightGameElement) as [GhostlightGameElement, GhostlightGameElement];
    const errors: { on: string; message: string; detailMessage: string; isError: boolean; name: string }[] = [];
    const record = (on: string) => (event: CustomEvent<{ error: Error; message: string }>) =>
      errors.push({ on, message: event.detail.message, detailMessage: event.detail.error.message, isError: event.detail.error instanceof Error, name: event.detail.error.name });
    one.addEventListener('error', record('one'));
    two.addEventListener('error', record('two'));
    const gameBefore = two.game!;

    two.setAttribute('seed', 'abc');
    await Promise.resolve();
    // The last good game goes on; the other element is untouched.
    two.step(2);
    one.step(2);
    const running = {
      twoSameGame: two.game === gameBefore && !gameBefore.destroyed,
      twoSeed: two.seed,
      twoScreen: two.state().screen,
      oneScreen: one.state().screen,
      hostText: document.getElementById('host')!.textContent,
    };

    // Refused from the start: no game at all, and `ready` says why.
    const fresh = document.createElement('ghostlight-game');
    fresh.id = 'fresh';
    fresh.setAttribute('seed', 'abc');
    fresh.setAttribute('size', '160x120');
    fresh.addEventListener('error', record('fresh'));
    document.body.append(fresh);
    await Promise.resolve();
    const readyError = await fresh.ready.then(
      () => 'resolved',
      (error: Error) => error.message,
    );
    let stepError = '';
    try {
      fresh.step(1);
    } catch (error) {
      stepError = (error as Error).message;
    }
    const freshState = { game: fresh.game, children: fresh.children.length, minHeight: fresh.style.minHeight };

    // Fixing it mounts the game.
    fresh.setAttribute('seed', '5');
    fresh.deterministic = true;
    fresh.level = window.elementPage!.level;
    await fresh.ready;
    return { errors, running, readyError, stepError, freshState, fixed: fresh.shadowRoot!.querySelectorAll('canvas').length };
  });
  const message = 'ghostlight-game: attribute seed is "abc"; expected a whole number from 0 to 4294967295';
  expect(result.errors).toEqual([
    { on: 'two', message, detailMessage: message, isError: true, name: 'GhostlightInputError' },
    { on: 'fresh', message, detailMessage: message, isError: true, name: 'GhostlightInputError' },
  ]);
  expect(result.running).toEqual({ twoSameGame: true, twoSeed: null, twoScreen: 'playing', oneScreen: 'playing', hostText: "the host page's own content" });
  expect(result.readyError).toBe(`ghostlight-game: ready: no game, as its attributes were refused (${message}); fix the attribute`);
  expect(result.stepError).toBe(`ghostlight-game: step: no game, as its attributes were refused (${message}); fix the attribute`);
  expect(result.freshState).toEqual({ game: null, children: 0, minHeight: '' });
  expect(result.fixed).toBe(1);
  expect(problems).toEqual([]);
});

test('removing the element destroys its game; moving it keeps the game', async ({ page }) => {
  const problems = await openElementPage(page);
  const result = await page.evaluate(async () => {
    const [one, two] = ['one', 'two'].map((id) => document.getElementById(id) as GhostlightGameElement) as [GhostlightGameElement, GhostlightGameElement];
    const game = one.game!;
    const canvas = one.shadowRoot!.querySelector('canvas')!;

    // Moved within one task: the same game, its canvas still in the element.
    const box = document.createElement('div');
    document.body.append(box);
    box.append(one);
    await Promise.resolve();
    const moved = { sameGame: one.game === game, destroyed: game.destroyed, canvasInside: canvas.getRootNode() === one.shadowRoot && canvas.isConnected };
    one.step(1);

    one.remove();
    await Promise.resolve();
    const removed = { game: one.game, destroyed: game.destroyed, canvasConnected: canvas.isConnected, canvases: one.shadowRoot!.querySelectorAll('canvas').length };
    two.step(1);

    // Back in the document: a new game.
    box.append(one);
    const again = one.game;
    await again!.ready;
    return { moved, removed, remounted: again !== game && one.shadowRoot!.querySelectorAll('canvas').length === 1, twoScreen: two.state().screen };
  });
  expect(result).toEqual({
    moved: { sameGame: true, destroyed: false, canvasInside: true },
    removed: { game: null, destroyed: true, canvasConnected: false, canvases: 0 },
    remounted: true,
    twoScreen: 'playing',
  });
  expect(problems).toEqual([]);
});

test('defineGhostlightGame is idempotent and refuses a tag taken by another class', async ({ page }) => {
  const problems = await openElementPage(page);
  const result = await page.evaluate(() => {
    const { define } = window.elementPage!;
    const first = customElements.get('ghostlight-game');
    const again = define();
    customElements.define('other-game', class extends HTMLElement {});
    let taken = '';
    try {
      define('other-game');
    } catch (error) {
      taken = `${(error as Error).name}: ${(error as Error).message}`;
    }
    let invalid = '';
    try {
      define('Game');
    } catch (error) {
      invalid = `${(error as Error).name}: ${(error as Error).message}`;
    }
    // A second tag gets a subclass (the registry takes each class once), and defining it again is fine.
    const second = define('my-game');
    const secondAgain = define('my-game');
    return {
      same: again === first,
      taken,
      invalid,
      second: second === secondAgain && second.prototype instanceof first! && customElements.get('my-game') === second,
    };
  });
  expect(result).toEqual({
    same: true,
    taken: "GhostlightInputError: defineGhostlightGame: <other-game> is already defined by another class (an anonymous class); pass another tag name, like defineGhostlightGame('my-ghostlight-game')",
    invalid: 'GhostlightInputError: defineGhostlightGame: tag name "Game" is not a valid custom element name; expected lowercase letters with a hyphen, like "ghostlight-game"',
    second: true,
  });
  expect(problems).toEqual([]);
});

test('an element with no height of its own gets display: block and a 240 px min-height; page CSS wins', async ({ page }) => {
  const problems = await openElementPage(page);
  const result = await page.evaluate(async () => {
    const style = document.createElement('style');
    style.textContent = '#styled { display: inline-block; width: 200px; height: 100px; }';
    document.head.append(style);
    const make = (id: string) => {
      const element = document.createElement('ghostlight-game');
      element.id = id;
      element.deterministic = true;
      element.level = window.elementPage!.level;
      document.body.append(element);
      return element;
    };
    const plain = make('plain');
    const styled = make('styled');
    await Promise.all([plain.ready, styled.ready]);
    const box = (element: HTMLElement) => {
      const canvas = element.shadowRoot!.querySelector('canvas')!;
      return { display: getComputedStyle(element).display, minHeight: element.style.minHeight, height: element.getBoundingClientRect().height, buffer: [canvas.width, canvas.height] };
    };
    return { plain: box(plain), styled: box(styled) };
  });
  // Buffers at the default quality (high, 100 %) of the 480 px wide page and of the 200×100 box.
  expect(result).toEqual({
    plain: { display: 'block', minHeight: '240px', height: 240, buffer: [464, 240] },
    styled: { display: 'inline-block', minHeight: '', height: 100, buffer: [200, 100] },
  });
  expect(problems).toEqual([]);
});

test('the host page\'s CSS does not reach the game: its menus and HUD live in the element\'s shadow root', async ({ page }) => {
  const problems = await openElementPage(page);
  const looks = await page.evaluate(async () => {
    // What issue 15 found leaking in: rules for every button and heading, and text properties the
    // element would pass down by inheritance.
    const style = document.createElement('style');
    style.textContent = [
      'button { text-transform: uppercase; background: red; }',
      'h2::before, h1::before { content: "LEAK "; }',
      'ghostlight-game { letter-spacing: 9px; font-family: serif; font-style: italic; text-transform: uppercase; text-align: right; }',
    ].join('\n');
    document.head.append(style);
    const element = document.getElementById('one') as HTMLElement & { ready: Promise<unknown>; pause(): void };
    await element.ready;
    element.pause();
    const shadow = element.shadowRoot!;
    const button = shadow.querySelector('.ghostlight-menu button')!;
    const title = shadow.querySelector('.ghostlight-menu-title')!;
    const buttonStyle = getComputedStyle(button);
    const titleStyle = getComputedStyle(title);
    return {
      inLightDom: element.querySelectorAll('*').length,
      button: { textTransform: buttonStyle.textTransform, background: buttonStyle.backgroundColor, fontStyle: buttonStyle.fontStyle },
      title: { before: getComputedStyle(title, '::before').content, textTransform: titleStyle.textTransform, fontFamily: titleStyle.fontFamily, textAlign: titleStyle.textAlign },
      hudLetterSpacing: getComputedStyle(shadow.querySelector('.ghostlight-hud-value')!).letterSpacing,
    };
  });
  console.log(`under the hostile page CSS: ${JSON.stringify(looks)}`);
  expect(looks.inLightDom).toBe(0);
  expect(looks.button).toEqual({ textTransform: 'none', background: 'rgba(64, 44, 110, 0.75)', fontStyle: 'normal' });
  expect(looks.title.before).toBe('none');
  expect(looks.title.textTransform).toBe('none');
  expect(looks.title.fontFamily).toContain('system-ui');
  expect(looks.title.textAlign).toBe('center');
  expect(looks.hudLetterSpacing).toBe('normal');
  expect(problems).toEqual([]);
});
