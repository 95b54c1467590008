// Opening the maze game in deterministic mode from a Playwright test: the page's URL flags, test
// levels served from e2e/levels/ in place of files under public/, and what a player sees (the
// HUD's text, the menu on screen) read from the page.

import { readFileSync } from 'node:fs';
import { expect, type Page } from '@playwright/test';
import type { GhostlightState } from '../../src/app/gameApi';

export interface OpenGameOptions {
  width?: number;
  height?: number;
  seed?: number;
  /** A bundled level name ("level2"), or test levels of e2e/levels/ played in order ("tiny,tiny-east"). */
  level?: string;
  /** Texts of test levels by name, used for those names in `level` instead of e2e/levels/NAME.txt. */
  levelTexts?: Readonly<Record<string, string>>;
  /** Skip the title screen. */
  play?: boolean;
  /** Sound on (deterministic mode is muted otherwise). */
  sound?: boolean;
  /** Seconds per frame (the page's default is 1/60). */
  fixedStep?: number;
  /** Where the maze's centre lies, as the URL flag takes it ("1e7,1e7"); default the origin. */
  origin?: string;
}

export interface GamePage {
  page: Page;
  problems: string[];
  step(frames: number): Promise<void>;
  /** Presses and releases a key between frames (keydown and keyup on the page). */
  press(key: string): Promise<void>;
  state(): Promise<GhostlightState>;
  hud(field: 'score' | 'lives' | 'level' | 'pellets'): Promise<string>;
  /** The data-screen of the menu on screen, or null while playing. */
  menu(): Promise<string | null>;
  expectClean(): Promise<void>;
}

const TEST_LEVELS = new URL('../levels/', import.meta.url);

export async function openGame(page: Page, options: OpenGameOptions = {}): Promise<GamePage> {
  const problems: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console.error: ${message.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  // 480 px wide: past the width where the touch pad shows by itself (touch.spec.ts covers the pad).
  const { width = 480, height = 320, seed = 7, level, levelTexts = {}, play = false, sound = false, fixedStep, origin } = options;
  await page.setViewportSize({ width, height });
  let levelFlag = '';
  if (level && !/^level\d+$/.test(level)) {
    // Test levels are served as if they were on the site, so the page loads them like any other.
    const names = level.split(',');
    for (const name of names) {
      const text = levelTexts[name] ?? readFileSync(new URL(`${name}.txt`, TEST_LEVELS), 'utf8');
      await page.route(`**/levels/test/${name}.txt`, (route) => route.fulfill({ body: text, contentType: 'text/plain' }));
    }
    levelFlag = `&level=${names.map((name) => `levels/test/${name}.txt`).join(',')}`;
  } else if (level) {
    levelFlag = `&level=${level}`;
  }
  await page.goto(`/?deterministic&seed=${seed}&size=${width}x${height}${levelFlag}${play ? '&play' : ''}${sound ? '&sound' : ''}${fixedStep ? `&step=${fixedStep}` : ''}${origin ? `&origin=${origin}` : ''}`);
  await page.waitForFunction(() => document.body.dataset.ghostlight !== undefined);
  const state = await page.evaluate(() => document.body.dataset.ghostlight);
  if (state !== 'ready') {
    const panel = await page.evaluate(() => document.querySelector('.ghostlight-error')?.textContent ?? '(no panel)');
    throw new Error(`the game did not start: ${panel}\n${problems.join('\n')}`);
  }
  return {
    page,
    problems,
    step: (frames) => page.evaluate((n) => window.ghostlightGame!.step(n), frames),
    async press(key) {
      await page.keyboard.down(key);
      await page.keyboard.up(key);
    },
    state: () => page.evaluate(() => window.ghostlightGame!.state()),
    // evaluate, not locator.textContent: that one waits up to the test timeout for a missing element.
    hud: (field) => page.evaluate((f) => document.querySelector(`[data-hud="${f}"]`)?.textContent ?? '(no HUD)', field),
    menu: () => page.evaluate(() => document.querySelector('.ghostlight-menu')?.getAttribute('data-screen') ?? null),
    async expectClean() {
      expect(problems).toEqual([]);
      const errors = await page.evaluate(() => window.ghostlightInstruments!.glErrors());
      expect(errors).toEqual([]);
    },
  };
}
