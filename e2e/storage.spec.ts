// The settings in the browser's real localStorage: a corrupt or foreign stored value is ignored
// with one warning and the game plays with the defaults (the next save replaces it, and that one
// survives a reload); a browser that blocks storage outright still plays. The unit tests of
// tests/settings/playerSettings.test.ts hold loadSettings to the same with fake storages.

import { expect, test, type Page } from '@playwright/test';
import { DEFAULT_SETTINGS, SETTINGS_STORAGE_KEY } from '../src/settings/playerSettings';
import type { QualityName } from '../src/settings/quality';

function warnings(page: Page): string[] {
  const seen: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'warning') seen.push(message.text());
  });
  return seen;
}

async function openPage(page: Page): Promise<void> {
  await page.goto('/?deterministic&size=96x64&play');
  await page.waitForFunction(() => document.body.dataset.ghostlight !== undefined);
  expect(await page.evaluate(() => document.body.dataset.ghostlight)).toBe('ready');
}

/** A quality picked as the player picks it, in the pause menu's settings: what the game keeps in storage. */
async function chooseQuality(page: Page, quality: QualityName): Promise<void> {
  await page.evaluate(() => window.ghostlightGame!.press('Escape'));
  await page.locator('.ghostlight-menu button[data-action="settings"]').click();
  await page.locator('.ghostlight-menu select[data-setting="quality"]').selectOption(quality);
  // Back to play, as the player would go.
  await page.locator('.ghostlight-menu button[data-action="back"]').click();
  await page.locator('.ghostlight-menu button[data-action="resume"]').click();
}

/** The game plays: a few frames run and the world's clock moves. */
async function expectPlays(page: Page): Promise<void> {
  const frameAfter = await page.evaluate(() => {
    window.ghostlightGame!.step(5);
    return window.ghostlightGame!.instance.world.time.frame;
  });
  expect(frameAfter).toBeGreaterThanOrEqual(5);
}

for (const [what, stored, warning] of [
  ['corrupt JSON', '{"volume": 0.4, "muted": tr', 'is not valid JSON'],
  ['a foreign shape', JSON.stringify({ volume: 0.4, muted: false, quality: 'low', theme: 'dark' }), '"theme" is not a setting'],
  ['a value out of range', JSON.stringify({ volume: 7, muted: false, quality: 'low' }), 'volume is 7; expected a number from 0 to 1'],
  ['another program\'s data', 'hello', 'is not valid JSON'],
] as const) {
  test(`a stored value with ${what} is ignored with a warning; the next save replaces it and survives a reload`, async ({ page }) => {
    const seen = warnings(page);
    await openPage(page);
    await page.evaluate(([key, value]) => localStorage.setItem(key, value), [SETTINGS_STORAGE_KEY, stored] as const);
    await page.reload();
    await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
    expect(await page.evaluate(() => window.ghostlightGame!.settings)).toEqual(DEFAULT_SETTINGS);
    expect(seen.filter((text) => text.startsWith('Settings:'))).toEqual([expect.stringContaining(warning)]);
    await expectPlays(page);

    await chooseQuality(page, 'medium');
    seen.length = 0;
    await page.reload();
    await page.waitForFunction(() => document.body.dataset.ghostlight === 'ready');
    expect(await page.evaluate(() => window.ghostlightGame!.settings)).toEqual({ ...DEFAULT_SETTINGS, quality: 'medium' });
    expect(seen.filter((text) => text.startsWith('Settings:'))).toEqual([]);
  });
}

test('a browser that blocks storage still plays, with one warning that settings will not last', async ({ page }) => {
  const seen = warnings(page);
  const uncaught: string[] = [];
  page.on('pageerror', (error) => uncaught.push(error.message));
  await page.addInitScript(() => {
    // What Chromium does with third-party storage blocked: touching localStorage throws.
    Object.defineProperty(window, 'localStorage', {
      get() {
        throw new DOMException('Access is denied for this document.', 'SecurityError');
      },
    });
  });
  await openPage(page);
  await expectPlays(page);
  // A change of settings still applies; it only cannot be kept.
  await chooseQuality(page, 'low');
  expect(await page.evaluate(() => window.ghostlightGame!.settings.quality)).toBe('low');
  expect(seen.filter((text) => text.startsWith('Settings:'))).toEqual([expect.stringContaining('no storage available')]);
  expect(uncaught).toEqual([]);
});

test('a storage that refuses writes (quota) warns, and the game goes on with the new setting', async ({ page }) => {
  const seen = warnings(page);
  await page.addInitScript(() => {
    Storage.prototype.setItem = function () {
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
  });
  await openPage(page);
  await chooseQuality(page, 'low');
  expect(await page.evaluate(() => window.ghostlightGame!.settings.quality)).toBe('low');
  expect(seen.filter((text) => text.startsWith('Settings:'))).toEqual([expect.stringContaining('could not write')]);
  await expectPlays(page);
});

test('a page\'s quality (mount option, attribute, setQuality) is that game\'s alone: the player\'s saved one stays', async ({ page }) => {
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  // An older build's settings, from before reduceFlashing: kept, and saved again with it.
  const stored = { volume: 0.4, muted: false, quality: 'high' };
  await page.evaluate(([key, value]) => localStorage.setItem(key, value), [SETTINGS_STORAGE_KEY, JSON.stringify(stored)] as const);
  const savedAfter = async (): Promise<unknown> => page.evaluate((key) => JSON.parse(localStorage.getItem(key) ?? 'null'), SETTINGS_STORAGE_KEY);

  // The element: its quality attribute at mount and changed live.
  await page.evaluate(async () => {
    window.GhostlightEmbed!.defineGhostlightGame();
    const element = document.createElement('ghostlight-game');
    element.setAttribute('quality', 'low');
    element.setAttribute('deterministic', '');
    element.setAttribute('size', '64x48');
    document.getElementById('one')!.append(element);
    await element.ready;
    element.setAttribute('quality', 'medium');
    await element.ready;
  });
  expect(await savedAfter()).toEqual(stored);

  // mount() with the option, then setQuality; then the player changes the volume in the menu: the
  // volume is kept, the saved quality is still the player's.
  await page.evaluate(async () => {
    const game = window.GhostlightEmbed!.mount(document.getElementById('two')!, { quality: 'low', deterministic: true, skipTitle: true, size: { width: 64, height: 48 } });
    await game.ready;
    game.setQuality('medium');
    game.press('Escape');
    (window as unknown as { storageGame: typeof game }).storageGame = game;
  });
  const menu = page.locator('#two .ghostlight-menu');
  await menu.locator('button[data-action="settings"]').click();
  await expect(menu.locator('select[data-setting="quality"]')).toHaveValue('medium');
  await menu.locator('input[data-setting="volume"]').fill('70');
  expect(await savedAfter()).toEqual({ ...stored, reduceFlashing: false, volume: 0.7 });

  // A quality the player picks is theirs, and kept.
  await menu.locator('select[data-setting="quality"]').selectOption('low');
  expect(await savedAfter()).toEqual({ ...stored, reduceFlashing: false, volume: 0.7, quality: 'low' });

  // Reduce flashing, ticked: saved, and the running game's ghost lights fade from now on.
  const reduced = () => page.evaluate(() => (window as unknown as { storageGame: { instance: { world: { ghostFlicker: { reduced: boolean } } } } }).storageGame.instance.world.ghostFlicker.reduced);
  expect(await reduced()).toBe(false);
  await menu.locator('input[data-setting="reduceFlashing"]').check();
  expect(await savedAfter()).toEqual({ ...stored, reduceFlashing: true, volume: 0.7, quality: 'low' });
  expect(await reduced()).toBe(true);
});
