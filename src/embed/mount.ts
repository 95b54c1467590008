// mount(): Ghostlight in someone else's page. The options are checked (options.ts) behind the
// handle's `ready`, so a bad one rejects it and fires `error` like any other failure to start;
// the handle is the game's one (app/handle.ts), the same the site's page and the element give.

import { startGame } from '../app/handle.js';
import type { GhostlightGame, GhostlightMountOptions } from './api.js';
import { checkMountOptions, resolveLevels } from './options.js';

export function mount(container: HTMLElement, options?: GhostlightMountOptions): GhostlightGame {
  return startGame(container, () => {
    const checked = checkMountOptions(options);
    const { levels, startLevel } = resolveLevels(checked.level);
    return {
      levels,
      startLevel,
      baseUrl: document.baseURI,
      keyboardTarget: container,
      seed: checked.seed,
      deterministic: checked.deterministic,
      fixedStep: checked.fixedStep,
      size: checked.size,
      maxPixelRatio: checked.maxPixelRatio,
      muted: checked.muted,
      controls: checked.controls,
      quality: checked.quality,
      skipTitle: checked.skipTitle,
      storage: checked.storage,
      lazy: checked.loading === 'lazy',
      autofocus: checked.autofocus,
      label: checked.label,
      reduceFlashing: checked.reduceFlashing,
    };
  });
}
