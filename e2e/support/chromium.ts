// Finds a Chromium for the browser tests: $CHROMIUM_PATH, then Debian's /usr/bin/chromium, then the
// one Playwright downloads. With none, one error says how to get one.

import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

export interface ChromiumSearch {
  environment: Record<string, string | undefined>;
  /** System paths to try, in order. */
  candidates: readonly string[];
  /** Where Playwright's own download would be ('' when it cannot say). */
  playwrightPath: () => string;
  exists: (path: string) => boolean;
}

function playwrightOwnChromium(): string {
  try {
    return chromium.executablePath();
  } catch {
    // Playwright throws when its own browser was never downloaded; the search then goes on.
    return '';
  }
}

const SYSTEM_SEARCH: ChromiumSearch = {
  environment: process.env,
  candidates: ['/usr/bin/chromium', '/usr/bin/chromium-browser'],
  playwrightPath: playwrightOwnChromium,
  exists: existsSync,
};

export function findChromium(search: ChromiumSearch = SYSTEM_SEARCH): string {
  const fromEnvironment = search.environment.CHROMIUM_PATH;
  if (fromEnvironment) {
    if (search.exists(fromEnvironment)) return fromEnvironment;
    throw new Error(`CHROMIUM_PATH is "${fromEnvironment}", but no file is there. Point it at a Chromium binary, or unset it.`);
  }
  for (const path of [...search.candidates, search.playwrightPath()]) if (path && search.exists(path)) return path;
  throw new Error(
    'No Chromium found for the browser tests. Install one with `apt-get install chromium` (Debian/Ubuntu) ' +
      'or `npx playwright install chromium`, or set CHROMIUM_PATH to a Chromium binary.',
  );
}

/** WebGL2 on the CPU (SwiftShader), off the network, as root where needed. */
export const CHROMIUM_ARGS = [
  '--no-sandbox',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--disable-default-apps',
  '--mute-audio',
];
