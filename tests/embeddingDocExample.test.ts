// docs/embedding.md's "Screenshot-testing your embed" example is the browser test that npm test
// runs, word for word, so the copy page authors take cannot drift from the one that passes.

import { readFileSync } from 'node:fs';
import { expect, it } from 'vitest';

it('docs/embedding.md quotes e2e/screenshotYourEmbed.spec.ts exactly', () => {
  const guide = readFileSync(new URL('../docs/embedding.md', import.meta.url), 'utf8');
  const spec = readFileSync(new URL('../e2e/screenshotYourEmbed.spec.ts', import.meta.url), 'utf8');
  expect(guide).toContain('## Screenshot-testing your embed');
  expect(guide).toContain('```ts\n' + spec + '```');
});
