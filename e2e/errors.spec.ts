// The page never shows a blank canvas without saying why: no WebGL2, a context the browser
// refuses, a shader that does not compile, and a bad URL flag each get a panel with the reason.

import { expect, test, type Page } from '@playwright/test';

async function panelText(page: Page): Promise<string> {
  const panel = page.locator('.ghostlight-error');
  await expect(panel).toBeVisible();
  await expect(page.locator('body')).toHaveAttribute('data-ghostlight', 'error');
  return (await panel.textContent()) ?? '';
}

test('a browser without WebGL2 is told so', async ({ page }) => {
  await page.addInitScript(() => {
    delete (window as { WebGL2RenderingContext?: unknown }).WebGL2RenderingContext;
  });
  await page.goto('/');
  expect(await panelText(page)).toContain('This browser has no WebGL2, which Ghostlight needs');
});

test('a WebGL2 context the browser will not create is explained', async ({ page }) => {
  await page.addInitScript(() => {
    const original = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
      return type === 'webgl2' ? null : (original as (...args: unknown[]) => unknown).call(this, type, ...rest);
    } as typeof original;
  });
  await page.goto('/');
  expect(await panelText(page)).toContain('would not create a context');
  await expect(page.locator('canvas')).toHaveCount(0);
});

test('a shader compile error names the .glsl file and line', async ({ page }) => {
  await page.addInitScript(() => {
    const original = WebGL2RenderingContext.prototype.shaderSource;
    WebGL2RenderingContext.prototype.shaderSource = function (shader, source) {
      original.call(this, shader, source.replace('light_weights(n, v,', 'light_weights(n, undeclared_vector,'));
    };
  });
  await page.goto('/');
  const text = await panelText(page);
  expect(text).toContain('lit program: the fragment stage did not compile');
  expect(text).toMatch(/src\/shaders\/lit\.frag\.glsl:\d+: \[.*undeclared_vector/);
});

test('a bad URL flag says which and what it expects', async ({ page }) => {
  await page.goto('/?deterministic&size=big');
  expect(await panelText(page)).toContain('URL flag "size" is "big"; expected WIDTHxHEIGHT in pixels (1 to 8192 each), like 160x120');
});
