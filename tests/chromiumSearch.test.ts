// How the browser tests find a Chromium: $CHROMIUM_PATH, then system paths, then Playwright's
// own; and the one message a user gets when there is none.

import { describe, expect, it } from 'vitest';
import { findChromium, type ChromiumSearch } from '../e2e/support/chromium';

function search(files: string[], environment: Record<string, string> = {}, playwrightPath = ''): ChromiumSearch {
  return {
    environment,
    candidates: ['/usr/bin/chromium', '/usr/bin/chromium-browser'],
    playwrightPath: () => playwrightPath,
    exists: (path) => files.includes(path),
  };
}

describe('findChromium', () => {
  it('prefers CHROMIUM_PATH, then the system paths in order, then Playwright\'s download', () => {
    const all = ['/opt/chrome', '/usr/bin/chromium', '/usr/bin/chromium-browser', '/pw/chrome'];
    expect(findChromium(search(all, { CHROMIUM_PATH: '/opt/chrome' }, '/pw/chrome'))).toBe('/opt/chrome');
    expect(findChromium(search(all, {}, '/pw/chrome'))).toBe('/usr/bin/chromium');
    expect(findChromium(search(['/usr/bin/chromium-browser', '/pw/chrome'], {}, '/pw/chrome'))).toBe('/usr/bin/chromium-browser');
    expect(findChromium(search(['/pw/chrome'], {}, '/pw/chrome'))).toBe('/pw/chrome');
  });

  it('says how to get a Chromium when there is none', () => {
    expect(() => findChromium(search([]))).toThrow(
      'No Chromium found for the browser tests. Install one with `apt-get install chromium` (Debian/Ubuntu) ' +
        'or `npx playwright install chromium`, or set CHROMIUM_PATH to a Chromium binary.',
    );
  });

  it('refuses a CHROMIUM_PATH that points at nothing instead of silently using another browser', () => {
    expect(() => findChromium(search(['/usr/bin/chromium'], { CHROMIUM_PATH: '/nowhere/chrome' }))).toThrow(
      'CHROMIUM_PATH is "/nowhere/chrome", but no file is there',
    );
  });
});
