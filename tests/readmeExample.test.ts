// The README's "Screenshot-testing your embed" example is the browser test that npm test runs,
// word for word, so the copy page authors take cannot drift from the one that passes.

import { readFileSync } from 'node:fs';
import { expect, it } from 'vitest';

it('README quotes e2e/screenshotYourEmbed.spec.ts exactly', () => {
  const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8');
  const spec = readFileSync(new URL('../e2e/screenshotYourEmbed.spec.ts', import.meta.url), 'utf8');
  expect(readme).toContain('## Screenshot-testing your embed');
  expect(readme).toContain('```ts\n' + spec + '```');
});
