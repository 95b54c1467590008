// Every snippet of the README's "Embed" section, run as written: each HTML page as the page itself,
// each JavaScript module inside a page that gives it what the README says it needs (a
// <div id="game">) and resolves the bare 'ghostlight' as a bundler would, through an import map.
// The library is built fresh for this test, into a folder of its own.

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { expect, test } from '@playwright/test';

const ROOT = resolve(import.meta.dirname, '..');
const ORIGIN = 'http://snippet.test';

interface Snippet {
  language: 'js' | 'html';
  code: string;
}

/** The fenced js and html blocks between "## Embed" and the next section. */
function embedSnippets(): Snippet[] {
  const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
  const start = readme.indexOf('\n## Embed\n');
  const end = readme.indexOf('\n## ', start + 1);
  const section = readme.slice(start, end === -1 ? undefined : end);
  return [...section.matchAll(/```(js|html)\n([\s\S]*?)```/g)].map((match) => ({ language: match[1] as Snippet['language'], code: match[2]! }));
}

/** The page a snippet runs in: an HTML snippet is one; a module gets its container and an import map. */
function pageFor(snippet: Snippet): string {
  if (snippet.language === 'html') return snippet.code;
  return [
    '<!doctype html>',
    '<meta charset="utf-8">',
    '<script type="importmap">{ "imports": { "ghostlight": "./ghostlight.js" } }</script>',
    '<div id="game" style="width: 320px; height: 240px"></div>',
    `<script type="module">\n${snippet.code}</script>`,
  ].join('\n');
}

const snippets = embedSnippets();
let library = '';

test.beforeAll(() => {
  const outDir = mkdtempSync(join(tmpdir(), 'ghostlight-readme-'));
  execFileSync(join(ROOT, 'node_modules/.bin/vite'), ['build', '-c', 'vite.lib.config.ts', '--outDir', outDir, '--logLevel', 'error'], { cwd: ROOT, stdio: 'pipe' });
  library = readFileSync(join(outDir, 'ghostlight.js'), 'utf8');
});

test('the README has the three ways in: a bundler module, a plain script module, the element', () => {
  expect(snippets.map((snippet) => snippet.language)).toEqual(['js', 'html', 'html']);
  expect(snippets[0]!.code).toContain("from 'ghostlight'");
  expect(snippets[1]!.code).toContain("from './ghostlight.js'");
  expect(snippets[2]!.code).toContain('<ghostlight-game');
});

snippets.forEach((snippet, index) => {
  test(`README snippet ${index + 1} (${snippet.language}) runs as written: the game is ready and nothing fails`, async ({ page }) => {
    const problems: string[] = [];
    const logged: string[] = [];
    page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
    page.on('console', (message) => {
      if (message.type() === 'error') problems.push(`console.error: ${message.text()}`);
      else logged.push(message.text());
    });
    await page.route(`${ORIGIN}/**`, async (route) => {
      const path = new URL(route.request().url()).pathname;
      if (path === '/') await route.fulfill({ contentType: 'text/html', body: pageFor(snippet) });
      else if (path === '/ghostlight.js') await route.fulfill({ contentType: 'text/javascript', body: library });
      else await route.fulfill({ status: 404, body: `not part of the snippet: ${path}` });
    });
    await page.goto(`${ORIGIN}/`);
    // What the page says: "ready", or why not (a failing snippet never logs it).
    const outcome = (): string => (problems.length > 0 ? problems.join('; ') : logged.includes('ready') ? 'ready' : 'not ready yet');
    await expect.poll(outcome, { message: 'the snippet logs "ready"' }).toBe('ready');
    // A canvas the game draws into, and no error panel in its place.
    const canvas = page.locator('canvas');
    await expect(canvas).toHaveCount(1);
    expect(await canvas.evaluate((element) => (element as HTMLCanvasElement).width)).toBeGreaterThan(0);
    await expect(page.locator('.ghostlight-error')).toHaveCount(0);
    expect(problems).toEqual([]);
  });
});
