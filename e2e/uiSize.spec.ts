// The HUD and the menus are sized by the game's element, not the page: the same element has the
// same text in a small viewport and a large one, and from 160×120 up every menu's panel and its
// buttons lie inside the element, and the HUD clears the touch pad's buttons.

import { expect, test, type Page } from '@playwright/test';

interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

// The smallest, the compact layout's largest and the full layout's smallest (styles.ts), the tests' size, a large one.
const SIZES = [[160, 120], [279, 209], [280, 210], [320, 240], [640, 480]] as const;

/** The many-games page with one game, its element `width` × `height`, in a viewport of `viewport`. */
async function openSized(page: Page, [width, height]: readonly [number, number], viewport: { width: number; height: number }): Promise<void> {
  await page.setViewportSize(viewport);
  await page.goto('/e2e/pages/many.html?count=1');
  await page.addStyleTag({ content: `ghostlight-game { width: ${width}px; height: ${height}px; }` });
  await page.waitForFunction(() => window.manyPage?.log.ready.length === 1);
}

/** What the layout of the screen on show measures: font sizes, and the boxes that must fit. */
async function layout(page: Page) {
  return page.evaluate(() => {
    const element = window.manyPage!.elements[0]!;
    const box = (node: Element): { x: number; y: number; width: number; height: number } => {
      const { x, y, width, height } = node.getBoundingClientRect();
      return { x, y, width, height };
    };
    const shown = (node: Element): boolean => getComputedStyle(node).display !== 'none' && node.getClientRects().length > 0;
    const panel = element.shadowRoot!.querySelector('.ghostlight-menu-panel');
    const hud = element.shadowRoot!.querySelector('.ghostlight-hud');
    return {
      element: box(element),
      hudFont: hud ? getComputedStyle(hud).fontSize : null,
      menuFont: panel ? getComputedStyle(panel).fontSize : null,
      panel: panel ? { ...box(panel), overflowsSideways: panel.scrollWidth > panel.clientWidth, overflowsDown: panel.scrollHeight > panel.clientHeight } : null,
      buttons: panel ? [...panel.querySelectorAll('button')].filter(shown).map(box) : [],
      hudItems: hud && shown(hud) ? [...hud.querySelectorAll('.ghostlight-hud-item')].filter(shown).map(box) : [],
      padButtons: [...element.shadowRoot!.querySelectorAll('.ghostlight-touchpad-button')].filter(shown).map(box),
    };
  });
}

const inside = (inner: Box, outer: Box): boolean =>
  inner.x >= outer.x - 0.5 && inner.y >= outer.y - 0.5 && inner.x + inner.width <= outer.x + outer.width + 0.5 && inner.y + inner.height <= outer.y + outer.height + 0.5;
const overlap = (a: Box, b: Box): boolean => a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;

test('the same element has the same text size in a small viewport and a large one', async ({ page }) => {
  const fonts: Record<string, string | null>[] = [];
  for (const viewport of [{ width: 400, height: 300 }, { width: 1400, height: 900 }]) {
    await openSized(page, [320, 240], viewport);
    const { menuFont } = await layout(page);
    await page.evaluate(() => (window.manyPage!.elements[0] as unknown as { game: { restart(): void } }).game.restart());
    await expect(page.locator('.ghostlight-hud')).toBeVisible();
    const { hudFont } = await layout(page);
    fonts.push({ menuFont, hudFont });
  }
  console.log(`a 320×240 game: ${JSON.stringify(fonts[0])} in a 400×300 viewport, ${JSON.stringify(fonts[1])} in 1400×900`);
  expect(fonts[1]).toEqual(fonts[0]);
  // 3.6 % of the element's smaller side, at least 11 px: 240 × 0.036 = 8.6, so 11 px.
  expect(fonts[0]).toEqual({ menuFont: '11px', hudFont: '11px' });
});

for (const size of SIZES) {
  test(`a ${size[0]}×${size[1]} game: each screen's panel and buttons inside it, and the HUD clear of the touch pad`, async ({ page }) => {
    await openSized(page, size, { width: 700, height: 520 });
    const problems: string[] = [];
    const check = async (screen: string, { scrolls }: { scrolls: boolean }): Promise<void> => {
      const measured = await layout(page);
      if (!measured.panel) {
        problems.push(`${screen}: no menu panel`);
        return;
      }
      if (!inside(measured.panel, measured.element)) problems.push(`${screen}: the panel ${JSON.stringify(measured.panel)} leaves the element ${JSON.stringify(measured.element)}`);
      if (measured.panel.overflowsSideways) problems.push(`${screen}: the panel's content is wider than the panel`);
      // The settings may scroll at the smallest sizes; the other screens show everything at once.
      if (!scrolls) {
        if (measured.panel.overflowsDown) problems.push(`${screen}: the panel's content is taller than the panel`);
        for (const button of measured.buttons) if (!inside(button, measured.element)) problems.push(`${screen}: a button ${JSON.stringify(button)} leaves the element`);
        if (measured.buttons.length === 0) problems.push(`${screen}: no button shown`);
      }
    };
    await check('title', { scrolls: false });
    await page.evaluate(() => (window.manyPage!.elements[0] as unknown as { game: { restart(): void } }).game.restart());
    await expect(page.locator('.ghostlight-hud')).toBeVisible();
    const playing = await layout(page);
    for (const item of playing.hudItems) {
      if (!inside(item, playing.element)) problems.push(`playing: a HUD item ${JSON.stringify(item)} leaves the element`);
      for (const button of playing.padButtons) if (overlap(item, button)) problems.push(`playing: a HUD item ${JSON.stringify(item)} covers a touch pad button ${JSON.stringify(button)}`);
    }
    if (playing.hudItems.length === 0) problems.push('playing: no HUD item shown');
    await page.evaluate(() => (window.manyPage!.elements[0] as unknown as { game: { pause(): void } }).game.pause());
    await check('paused', { scrolls: false });
    await page.locator('[data-action="settings"]').click();
    await check('settings', { scrolls: true });
    console.log(`${size[0]}×${size[1]}: ${playing.hudItems.length} HUD items, ${playing.padButtons.length} pad buttons; ${problems.length} problems`);
    expect(problems).toEqual([]);
  });
}
