// The Playwright side of the peer pages: one RendererBench per engine configuration, each a page
// path, a `?config=` and the window property its page exposes (window.peerBench for the pages built
// on peerPage.ts, window.threeBench for three.js's), so that a benchmark holds every peer in one
// loop with Ghostlight.

import type { Browser, Page } from '@playwright/test';
import type { RendererBench } from './threeDriver';

export interface PeerPage {
  /** The RendererBench's name, as the results and tables print it. */
  name: string;
  /** The page under the dev server's root, with its query (the configuration). */
  path: string;
  /** The window property the page exposes, and the <body data-…="ready"> key it sets when it has. */
  global: 'peerBench' | 'threeBench';
  readyKey: 'peerBench' | 'threeBench';
}

export const BABYLON: PeerPage = { name: 'Babylon.js', path: '/bench/pages/babylon.html?config=default', global: 'peerBench', readyKey: 'peerBench' };
export const BABYLON_FROZEN: PeerPage = { name: 'Babylon.js (frozen)', path: '/bench/pages/babylon.html?config=frozen', global: 'peerBench', readyKey: 'peerBench' };
export const PLAYCANVAS: PeerPage = { name: 'PlayCanvas', path: '/bench/pages/playcanvas.html?config=forward', global: 'peerBench', readyKey: 'peerBench' };
export const PLAYCANVAS_CLUSTERED: PeerPage = { name: 'PlayCanvas (clustered)', path: '/bench/pages/playcanvas.html?config=clustered', global: 'peerBench', readyKey: 'peerBench' };
export const THREE: PeerPage = { name: 'three.js', path: '/bench/pages/three.html', global: 'threeBench', readyKey: 'threeBench' };

/** The pixels × lights floor (bench/pages/floor.ts), shading `pixels` pixels: as many as Ghostlight's frame covers. */
export const floorPage = (pixels: number): PeerPage => ({ name: 'pixels × lights floor', path: `/bench/pages/floor.html?pixels=${pixels}`, global: 'peerBench', readyKey: 'peerBench' });

/** Every peer configuration, three.js first (the one the tables' ratio column is taken against). */
export const PEER_PAGES: readonly PeerPage[] = [THREE, BABYLON, BABYLON_FROZEN, PLAYCANVAS, PLAYCANVAS_CLUSTERED];

/** `GHOSTLIGHT_BENCH_PEERS=three.js,PlayCanvas` keeps only those (by name); default all. */
export function selectedPeers(env = process.env.GHOSTLIGHT_BENCH_PEERS): readonly PeerPage[] {
  if (!env?.trim()) return PEER_PAGES;
  const names = env.split(',').map((name) => name.trim());
  const unknown = names.filter((name) => !PEER_PAGES.some((peer) => peer.name === name));
  if (unknown.length > 0) throw new Error(`GHOSTLIGHT_BENCH_PEERS names ${unknown.join(', ')}; known: ${PEER_PAGES.map((peer) => peer.name).join(', ')}`);
  return PEER_PAGES.filter((peer) => names.includes(peer.name));
}

export function peerBench(page: Page, peer: PeerPage): RendererBench {
  const { global } = peer;
  return {
    name: peer.name,
    async load(scene, size, options = {}) {
      await page.setViewportSize({ width: Math.max(size.width, 320), height: Math.max(size.height, 240) });
      await openBenchPage(page, peer);
      await page.evaluate(({ global, scene, size, options }) => window[global]!.load(scene, size, options), { global, scene, size, options });
    },
    run: (frames, options = {}) => page.evaluate(({ global, frames, options }) => window[global]!.run(frames, options), { global, frames, options }),
    readPixels: () => page.evaluate((global) => window[global]!.readPixels(), global),
    frameStats: () => page.evaluate((global) => window[global]!.frameStats(), global),
  };
}

const settled = new WeakMap<Page, Set<string>>();

/**
 * Opens a peer page and waits for its bench. The project's Vite config pre-bundles only the game's
 * dependencies, so the dev server may discover an engine on the first visit, optimise it and reload
 * the page: the first visit of each page waits out such a reload, so none comes under a run.
 */
export async function openBenchPage(page: Page, peer: Pick<PeerPage, 'path' | 'readyKey'>): Promise<void> {
  const ready = (): Promise<unknown> =>
    page.waitForFunction((key) => document.body.dataset[key] === 'ready', peer.readyKey, { timeout: 120_000 });
  await page.goto(peer.path);
  await ready();
  const seen = settled.get(page) ?? new Set<string>();
  settled.set(page, seen);
  const file = peer.path.split('?')[0]!;
  if (seen.has(file)) return;
  const reloaded = await page.waitForEvent('load', { timeout: 2_000 }).then(
    () => true,
    () => false,
  );
  if (reloaded) await ready();
  seen.add(file);
}

/**
 * Visits every peer page once, in a page of its own, before a benchmark loads anything: when the
 * dev server optimises a newly met engine it reloads every page it serves, which would reload a
 * page already loaded (and lose its scene) in the middle of an interleaved run.
 */
export async function primePeerPages(browser: Browser, peers: readonly PeerPage[] = PEER_PAGES): Promise<void> {
  const page = await browser.newPage();
  try {
    for (const peer of peers) await openBenchPage(page, peer);
  } finally {
    await page.close();
  }
}
