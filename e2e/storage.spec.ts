// The settings in the browser's real localStorage: a corrupt or foreign stored value is ignored
// with one warning and the game plays with the defaults (the next save replaces it, and that one
// survives a reload); a browser that blocks storage outright still plays. The unit tests of
// tests/settings/playerSettings.test.ts hold loadSettings to the same with fake storages.

import { expect, test, type Page } from '@playwright/test';
import { DEFAULT_SETTINGS, SETTINGS_STORAGE_KEY } from '../src/settings/playerSettings';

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

    await page.evaluate(() => window.ghostlightGame!.setQuality('medium'));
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
  await page.evaluate(() => window.ghostlightGame!.setQuality('low'));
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
  await page.evaluate(() => window.ghostlightGame!.setQuality('low'));
  expect(await page.evaluate(() => window.ghostlightGame!.settings.quality)).toBe('low');
  expect(seen.filter((text) => text.startsWith('Settings:'))).toEqual([expect.stringContaining('could not write')]);
  await expectPlays(page);
});
