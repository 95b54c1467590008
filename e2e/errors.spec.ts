// The page never shows a blank canvas without saying why: no WebGL2, a context the browser
// refuses, a shader that does not compile (file, line and source quoted), a program the driver
// will not link (its log quoted), and a bad URL flag each get a panel with the reason. An embedder
// hears of it too: `ready` rejects and `error` fires, and nothing is thrown at the host page.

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
    for (const prototype of [HTMLCanvasElement.prototype, OffscreenCanvas.prototype] as { getContext: (...args: unknown[]) => unknown }[]) {
      const original = prototype.getContext;
      prototype.getContext = function (this: unknown, type: unknown, ...rest: unknown[]) {
        return type === 'webgl2' ? null : original.call(this, type, ...rest);
      };
    }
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
  // The first lit program the page builds: the default quality's, per fragment, with one light slot.
  expect(text).toMatch(/litPerFragment\.\d+ program: the fragment stage did not compile/);
  // The call is inside the sum's macro: the message quotes the line that expands it.
  expect(text).toMatch(/src\/shaders\/lightSum\.glsl:\d+: \[FOR_EACH_LIGHT\(ADD_LIGHT\)\] 'undeclared_vector' : undeclared identifier/);
});

test('a bad URL flag says which and what it expects', async ({ page }) => {
  await page.goto('/?deterministic&size=big');
  expect(await panelText(page)).toContain('URL flag "size" is "big"; expected WIDTHxHEIGHT in pixels (1 to 8192 each), like 160x120');
});

test('a program that does not link names the program and quotes the driver\'s log', async ({ page }) => {
  await page.addInitScript(() => {
    // A driver that refuses to link the emitters' program (as some do past their varying limits).
    const getParameter = WebGL2RenderingContext.prototype.getProgramParameter;
    const getLog = WebGL2RenderingContext.prototype.getProgramInfoLog;
    const refused = new WeakSet<WebGLProgram>();
    const attach = WebGL2RenderingContext.prototype.attachShader;
    WebGL2RenderingContext.prototype.attachShader = function (program, shader) {
      if (this.getShaderSource(shader)?.includes('flat in vec3 emitted;')) refused.add(program);
      attach.call(this, program, shader);
    };
    WebGL2RenderingContext.prototype.getProgramParameter = function (program, name) {
      return name === this.LINK_STATUS && refused.has(program) ? false : getParameter.call(this, program, name);
    };
    WebGL2RenderingContext.prototype.getProgramInfoLog = function (program) {
      return refused.has(program) ? 'error: too many varyings (test driver)' : getLog.call(this, program);
    };
  });
  await page.goto('/');
  const text = await panelText(page);
  expect(text).toContain('emissive program: the stages did not link');
  expect(text).toContain('error: too many varyings (test driver)');
});

// An embedder's page: the failure reaches it as a rejected `ready` and an `error` event, the panel
// says why in the game's box, and nothing is thrown at the page.
for (const [what, breakIt, expected] of [
  ['no WebGL2', () => { delete (window as { WebGL2RenderingContext?: unknown }).WebGL2RenderingContext; }, 'This browser has no WebGL2'],
  ['a shader that does not compile', () => {
    const original = WebGL2RenderingContext.prototype.shaderSource;
    WebGL2RenderingContext.prototype.shaderSource = function (shader, source) {
      original.call(this, shader, source.replace('light_weights(n, v,', 'light_weights(n, undeclared_vector,'));
    };
  }, 'undeclared_vector'],
] as const) {
  test(`an embedded game with ${what} rejects ready, fires error and shows the panel, throwing nothing`, async ({ page }) => {
    const uncaught: string[] = [];
    page.on('pageerror', (error) => uncaught.push(error.message));
    await page.addInitScript(breakIt);
    await page.goto('/e2e/pages/embed.html');
    await page.waitForFunction(() => document.body.dataset.embed === 'loaded');
    const result = await page.evaluate(async () => {
      const box = document.getElementById('one')!;
      const game = window.GhostlightEmbed!.mount(box, { deterministic: true, skipTitle: true, size: { width: 96, height: 64 }, storage: null });
      const events: string[] = [];
      game.on('error', ({ message }) => events.push(message));
      const rejected = await game.ready.then(() => 'resolved', (error: Error) => error.message);
      return { rejected, events, panel: box.querySelector('.ghostlight-error')?.textContent ?? '(no panel)', host: document.getElementById('host')!.textContent };
    });
    expect(result.rejected).toContain(expected);
    expect(result.events).toEqual([result.rejected]);
    expect(result.panel).toContain(expected);
    expect(result.host).toBe("the host page's own content");
    expect(uncaught).toEqual([]);
  });
}
