// Inside the sandboxed iframe: mount a deterministic game, play a little, and tell the parent
// how it went (it cannot reach in: the frame's origin is opaque).

import { mount } from '../../src/embed/index';

async function run(): Promise<unknown> {
  const storageBlocked = (() => {
    try {
      void window.localStorage;
      return false;
    } catch {
      return true;
    }
  })();
  const game = mount(document.getElementById('game')!, { deterministic: true, skipTitle: true, level: 'level1', size: { width: 160, height: 120 } });
  const events: string[] = [];
  game.on('score', ({ score }) => events.push(`score ${score}`));
  await game.ready;
  game.press('ArrowRight');
  game.step(2);
  game.press('ArrowUp');
  game.step(60);
  game.press('ArrowRight');
  game.step(60);
  const png = await game.capture();
  const state = game.state();
  return { ok: true, storageBlocked, score: state.score, events, pngBytes: png.length, origin: window.origin };
}

run().then(
  (report) => parent.postMessage(report, '*'),
  (error: unknown) => parent.postMessage({ ok: false, message: error instanceof Error ? error.message : String(error) }, '*'),
);
