// Finds a Chromium for the browser tests: $CHROMIUM_PATH, then Debian's /usr/bin/chromium, then the
// one Playwright downloads. With none, one error says how to get one.

import { existsSync } from 'node:fs';
import { chromium } from '@playwright/test';

export function findChromium(): string {
  const fromEnvironment = process.env.CHROMIUM_PATH;
  if (fromEnvironment) {
    if (existsSync(fromEnvironment)) return fromEnvironment;
    throw new Error(`CHROMIUM_PATH is "${fromEnvironment}", but no file is there. Point it at a Chromium binary, or unset it.`);
  }
  const candidates = ['/usr/bin/chromium', '/usr/bin/chromium-browser'];
  let playwrightOwn = '';
  try {
    playwrightOwn = chromium.executablePath();
  } catch {
    // Playwright throws when its own browser was never downloaded; fall through to the message.
  }
  for (const path of [...candidates, playwrightOwn]) if (path && existsSync(path)) return path;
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
