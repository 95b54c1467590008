// The embedded game under a strict Content-Security-Policy (no inline script or style, no eval)
// and inside a sandboxed iframe (scripts only: an opaque origin without storage): it runs, draws,
// styles its menus, and reports no violation.

import { expect, test } from '@playwright/test';
import type {} from './pages/sandbox';
import type {} from './pages/embed';

const CSP = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' data:",
  // The dev server's live-reload socket.
  "connect-src 'self' ws://127.0.0.1:*",
].join('; ');

test('under a strict CSP the game mounts, draws and styles its menus with no violation', async ({ page }) => {
  const violations: string[] = [];
  await page.exposeFunction('reportViolation', (text: string) => violations.push(text));
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (event) => {
      (window as unknown as { reportViolation: (text: string) => void }).reportViolation(`${event.violatedDirective} blocked ${event.blockedURI}`);
    });
  });
  await page.route('**/e2e/pages/embed.html', async (route) => {
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), 'content-security-policy': CSP } });
  });
  await page.goto('/e2e/pages/embed.html');
  await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
  const result = await page.evaluate(async () => {
    const box = document.getElementById('one')!;
    const game = window.GhostlightEmbed!.mount(box, { deterministic: true, level: 'level1', size: { width: 160, height: 120 }, storage: null });
    await game.ready;
    const menu = box.querySelector('.ghostlight-menu')!;
    const png = await game.capture();
    return { screen: game.state().screen, menuPosition: getComputedStyle(menu).position, pngBytes: png.length };
  });
  // The title menu is laid over the canvas by the game's stylesheet, which the policy let through.
  expect(result).toMatchObject({ screen: 'title', menuPosition: 'absolute' });
  expect(result.pngBytes).toBeGreaterThan(1000);
  expect(violations).toEqual([]);
});

test('in a sandboxed iframe (allow-scripts only) the game plays without storage', async ({ page }) => {
  // A sandboxed frame's origin is opaque, so every script it loads is a cross-origin request:
  // answered here as a host that serves its files to anyone (as a CDN would).
  await page.route('**/*', async (route) => {
    const response = await route.fetch();
    await route.fulfill({ response, headers: { ...response.headers(), 'access-control-allow-origin': '*' } });
  });
  await page.goto('/e2e/pages/sandbox.html');
  await page.waitForFunction(() => (window.sandboxMessages?.length ?? 0) > 0);
  const [report] = await page.evaluate(() => window.sandboxMessages!);
  expect(report).toMatchObject({ ok: true, storageBlocked: true, origin: 'null' });
  const { score, events, pngBytes } = report as { score: number; events: string[]; pngBytes: number };
  expect(score).toBeGreaterThan(0);
  expect(events.at(-1)).toBe(`score ${score}`);
  expect(pngBytes).toBeGreaterThan(1000);
});
