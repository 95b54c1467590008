// Hostile input to an embedded game, in the browser: what the Node tests (tests/embed/*Fuzz)
// cannot show. A mount() refused for hostile options or a bad level leaves its container exactly
// as it was but for its error panel, which stays inside the container; destroy() takes that away,
// and a later mount into the same container works. A <ghostlight-game> given a bad value in any
// attribute (a fixed list of hostile values, and fast-check's random strings made bad) keeps its
// running game as it was: the same game and canvas, the same state, an `error` event naming the
// attribute.

import fc from 'fast-check';
import { expect, test, type Page } from '@playwright/test';
import type { GhostlightGameElement } from '../src/embed/element';

/** Longest message a refusal may have (the Node tests hold each part to less). */
const MAX_MESSAGE_LENGTH = 400;

async function open(page: Page, path: string, loaded: string): Promise<string[]> {
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console.error: ${message.text().slice(0, 200)}`);
  });
  await page.goto(path);
  await page.waitForFunction((flag) => document.body.dataset[flag] === 'loaded', loaded);
  return problems;
}

test('a mount refused for hostile options leaves its container as it was but for its panel, inside it; destroy takes that away', async ({ page }) => {
  const problems = await open(page, '/e2e/pages/embed.html', 'embed');
  const cases = await page.evaluate(async () => {
    const { mount } = window.GhostlightEmbed!;
    const cyclic: Record<string, unknown> = { seed: 'x' };
    cyclic.self = cyclic;
    const { proxy: revoked, revoke } = Proxy.revocable({}, {});
    revoke();
    const hostile: [string, () => unknown][] = [
      ['cyclic', () => cyclic],
      ['a getter that throws', () => Object.defineProperty({}, 'seed', { enumerable: true, get: () => { throw new Error('no'); } })],
      ['a Proxy whose ownKeys throws', () => new Proxy({}, { ownKeys: () => { throw new Error('no keys'); } })],
      ['a revoked Proxy', () => revoked],
      ['a BigInt seed', () => ({ seed: 10n })],
      ['a symbol fixedStep', () => ({ fixedStep: Symbol('step') })],
      ['a megabyte quality', () => ({ quality: 'x'.repeat(1_000_000) })],
      ['NaN size', () => ({ size: { width: Number.NaN, height: 1 } })],
      ['a string maxPixelRatio', () => ({ maxPixelRatio: '2' })],
      ['Infinity fixedStep', () => ({ fixedStep: Infinity })],
      ['a __proto__ key', () => JSON.parse('{"__proto__": {"seed": 1}}')],
      ['an inherited seed', () => Object.create({ seed: 1 })],
      ['a bad storage', () => ({ storage: 'nope' })],
      ['a function', () => () => ({})],
      ['an unknown bundled level', () => ({ level: 'level9' })],
      ['a level text that does not parse', () => ({ level: '#####\n#P.x#\n#####', deterministic: true, storage: null })],
      ['a level text of a megabyte', () => ({ level: `${'#'.repeat(1_000_000)}\n`, storage: null })],
      ['a level URL of 3,000 characters', () => ({ level: `levels/${'a'.repeat(3_000)}.txt` })],
    ];
    const box = document.getElementById('one')!;
    const others = () => [document.getElementById('two')!.outerHTML, document.getElementById('host')!.outerHTML, document.head.children.length, document.adoptedStyleSheets.length];
    const before = box.outerHTML;
    const othersBefore = JSON.stringify(others());
    const results = [];
    for (const [label, options] of hostile) {
      const game = mount(box, options() as Parameters<typeof mount>[1]);
      let event = '';
      game.on('error', ({ message }) => (event = message));
      const rejected = await game.ready.then(() => 'resolved', (error: Error) => `${error.name}: ${error.message}`);
      const panel = box.querySelector<HTMLElement>('.ghostlight-error');
      const withoutPanel = box.cloneNode(true) as HTMLElement;
      withoutPanel.querySelector('.ghostlight-error')?.remove();
      const boxRect = box.getBoundingClientRect();
      const panelRect = panel?.getBoundingClientRect();
      const result = {
        label,
        rejected,
        event,
        children: [...box.children].map((child) => child.className),
        panelsInPage: document.querySelectorAll('.ghostlight-error').length,
        panelText: panel?.textContent ?? '',
        // The panel covers the container's box and nothing outside it (the box is static).
        panelInside: !!panelRect && panelRect.left === boxRect.left && panelRect.top === boxRect.top && panelRect.right === boxRect.right && panelRect.bottom === boxRect.bottom,
        containerUntouched: withoutPanel.outerHTML === before,
        othersUntouched: JSON.stringify(others()) === othersBefore,
        afterDestroy: '',
      };
      game.destroy();
      result.afterDestroy = box.outerHTML === before ? 'as before' : box.outerHTML.slice(0, 300);
      results.push(result);
    }
    return { results, position: getComputedStyle(box).position };
  });
  expect(cases.position).toBe('static');
  for (const c of cases.results) {
    const why = `${c.label}: ${c.rejected.slice(0, 300)}`;
    expect(c.rejected, why).toMatch(/^(GhostlightInputError: mount options: |LevelError: inline level:\d+:\d+: )/);
    expect(c.rejected.length, why).toBeLessThanOrEqual(MAX_MESSAGE_LENGTH);
    expect(c.event, why).toBe(c.rejected.replace(/^\w+: /, ''));
    expect(c, why).toMatchObject({ children: ['ghostlight-error'], panelsInPage: 1, panelInside: true, containerUntouched: true, othersUntouched: true, afterDestroy: 'as before' });
    expect(c.panelText, why).toContain(c.event);
  }
  // Two of them by their exact words.
  expect(cases.results.find((c) => c.label === 'a revoked Proxy')!.rejected).toBe(
    'GhostlightInputError: mount options: reading the options threw (TypeError: "Cannot perform \'IsArray\' on a proxy that…" (57 characters)); expected plain values',
  );
  expect(cases.results.find((c) => c.label === 'a megabyte quality')!.rejected).toBe(
    `GhostlightInputError: mount options: quality is "${'x'.repeat(40)}…" (1000000 characters); expected one of low, medium, high`,
  );
  expect(problems).toEqual([]);
});

test('a second mount into the container of a failed one (never destroyed) starts, and takes the stale panel away', async ({ page }) => {
  const problems = await open(page, '/e2e/pages/embed.html', 'embed');
  const result = await page.evaluate(async () => {
    const { mount } = window.GhostlightEmbed!;
    const box = document.getElementById('one')!;
    const before = box.outerHTML;
    const failed = mount(box, { seed: -1 });
    const firstError = await failed.ready.then(() => 'resolved', (error: Error) => error.message);
    const failedAgain = mount(box, { level: '###\n#P#\n###' });
    const secondError = await failedAgain.ready.then(() => 'resolved', (error: Error) => error.message);
    const panelsAfterTwo = [...box.querySelectorAll('.ghostlight-error')].map((panel) => panel.textContent);

    const game = mount(box, { deterministic: true, skipTitle: true, size: { width: 160, height: 120 }, storage: null, level: '#######\n#P..G #\n#######' });
    await game.ready;
    const running = {
      screen: game.state().screen,
      panels: box.querySelectorAll('.ghostlight-error').length,
      canvases: box.querySelectorAll('canvas').length,
    };
    // The handle's own input is checked too: a misspelt event or a listener that is not a function.
    const refusals: string[] = [];
    for (const call of [() => game.on('scroe' as 'score', () => {}), () => game.on('score', 'log' as unknown as () => void), () => game.off(Symbol('x') as unknown as 'score', () => {})]) {
      try {
        call();
        refusals.push('accepted');
      } catch (error) {
        refusals.push(`${(error as Error).name}: ${(error as Error).message}`);
      }
    }
    failed.destroy();
    failedAgain.destroy();
    const stillRunning = game.state().screen;
    game.destroy();
    return { firstError, secondError, panelsAfterTwo, running, refusals, stillRunning, restored: box.outerHTML === before ? true : box.outerHTML.slice(0, 300) };
  });
  expect(result.firstError).toBe('mount options: seed is -1; expected a whole number from 0 to 4294967295');
  expect(result.secondError).toMatch(/^inline level:\d+:\d+: /);
  // One panel, the latest failure's: not the first one's message on top of the second failure.
  expect(result.panelsAfterTwo).toEqual([`Ghostlight cannot runLevelError: ${result.secondError}`]);
  expect(result.running).toEqual({ screen: 'playing', panels: 0, canvases: 1 });
  expect(result.refusals).toEqual([
    'GhostlightInputError: on: event type "scroe" is not one a game fires; expected one of score, life-lost, level-complete, game-over, context-lost, context-restored, entity-isolated, ready, visibility, error',
    'GhostlightInputError: on: listener is "log"; expected a function',
    'GhostlightInputError: off: event type a symbol ("x") is not one a game fires; expected one of score, life-lost, level-complete, game-over, context-lost, context-restored, entity-isolated, ready, visibility, error',
  ]);
  expect(result.stillRunning).toBe('playing');
  expect(result.restored).toBe(true);
  expect(problems).toEqual([]);
});

/** Values each attribute refuses: the hostile classics, and random strings made bad by what starts them. */
function badAttributeValues(): Record<string, string[]> {
  const random = fc.sample(fc.string({ unit: 'binary', maxLength: 30 }), { numRuns: 3, seed: 3 });
  // A zero-width space starts no keyword, number or size; an "x" line is no level.
  const madeBad = random.map((text) => `\u200B${text}`);
  return {
    level: ['', '   ', 'level0', `level${'1'.repeat(5_000)}`, `https://example.com/${'a'.repeat(3_000)}`, `${'#'.repeat(70_000)}\n`, ...random.map((text) => `x${text}\n${text}`)],
    seed: ['', ' ', '-0', '0x10', '1e999', 'NaN', '4294967296', '7'.repeat(1_000_000), '١٢', ...madeBad],
    quality: ['', 'ultra', ' low', 'NaN', 'x'.repeat(1_000_000), ...madeBad],
    muted: ['yes', '1', '-0', 'NaN', 'true ', ...madeBad],
    controls: ['no', '0', '0x10', '1e999', ...madeBad],
    'max-pixel-ratio': ['1e999', 'NaN', '-0', '0x10', '', '9', 'Infinity', ...madeBad],
    deterministic: ['yes', '0', 'NaN', ...madeBad],
    'fixed-step': ['1e999', 'NaN', '-0', '0x10', '1/0', '0', '2', ...madeBad],
    size: ['0x10', '1e3x1e3', 'NaNxNaN', '-0x5', '8193x1', '', ...madeBad],
    'skip-title': ['no', 'NaN', ...madeBad],
  };
}

test('a bad value in any attribute leaves the running game as it was, with an error naming the attribute', async ({ page }) => {
  test.setTimeout(240_000);
  await page.setViewportSize({ width: 480, height: 320 });
  const problems = await open(page, '/e2e/pages/element.html', 'elementPage');
  const results = await page.evaluate(async (bad) => {
    const element = document.getElementById('one') as GhostlightGameElement;
    const errors: string[] = [];
    element.addEventListener('error', (event) => errors.push((event as CustomEvent<{ message: string }>).detail.message));
    const outcomes = [];
    for (const [name, values] of Object.entries(bad)) {
      await element.ready;
      // Progress the bad value must not undo: the player moved and ate a pellet.
      element.hold('ArrowLeft');
      element.step(10);
      element.release('ArrowLeft');
      const game = element.game!;
      const canvas = element.shadowRoot!.querySelector('canvas')!;
      const original = element.getAttribute(name);
      const before = JSON.stringify(element.state());
      const buffer = `${canvas.width}x${canvas.height}`;
      for (const value of values) {
        const seen = errors.length;
        element.setAttribute(name, value);
        // Reading `game` applies any change due now (it would otherwise wait for a microtask).
        const now = element.game;
        outcomes.push({
          name,
          value: value.length > 60 ? `${value.slice(0, 60)}… (${value.length})` : value,
          sameGame: now === game && !game.destroyed,
          sameCanvas: element.shadowRoot!.querySelector('canvas') === canvas && canvas.isConnected && `${canvas.width}x${canvas.height}` === buffer,
          sameState: JSON.stringify(element.state()) === before,
          errors: errors.slice(seen),
          panels: element.shadowRoot!.querySelectorAll('.ghostlight-error').length,
        });
      }
      // Still playable, then back to the good value (which mounts a new game, as any change does).
      element.step(1);
      if (original === null) element.removeAttribute(name);
      else element.setAttribute(name, original);
    }
    await element.ready;
    return { outcomes, screenAtEnd: element.state().screen };
  }, badAttributeValues());
  for (const outcome of results.outcomes) {
    const why = `${outcome.name}=${JSON.stringify(outcome.value)}: ${outcome.errors.join(' | ').slice(0, 300)}`;
    expect(outcome, why).toMatchObject({ sameGame: true, sameCanvas: true, sameState: true, panels: 0 });
    expect(outcome.errors, why).toHaveLength(1);
    const message = outcome.errors[0]!;
    if (outcome.name === 'level' && /^ghostlight-game attribute level:/.test(message)) expect(message, why).toMatch(/^ghostlight-game attribute level:\d+:\d+: .*expected/);
    else expect(message.startsWith(`ghostlight-game: attribute ${outcome.name} is "`), why).toBe(true);
    expect(message.length, why).toBeLessThanOrEqual(MAX_MESSAGE_LENGTH);
  }
  expect(results.outcomes.length).toBeGreaterThan(60);
  expect(results.screenAtEnd).toBe('playing');
  expect(problems).toEqual([]);
});
