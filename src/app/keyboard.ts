// Keyboard to actions: arrows or WASD move, E/Space rise, Q/Shift sink (free camera), C switches
// between the follow and the free camera.

import { pressAction, releaseAction, type Action, type Input } from '../ecs/input.js';

export const KEY_BINDINGS: Readonly<Record<string, Action>> = {
  ArrowUp: 'forward', KeyW: 'forward',
  ArrowDown: 'back', KeyS: 'back',
  ArrowLeft: 'left', KeyA: 'left',
  ArrowRight: 'right', KeyD: 'right',
  KeyE: 'up', Space: 'up',
  KeyQ: 'down', ShiftLeft: 'down', ShiftRight: 'down',
  KeyC: 'toggleCamera',
};

/** Listens on `target` until the returned function is called. */
export function attachKeyboard(target: EventTarget, input: Input): () => void {
  const onDown = (event: Event): void => {
    const key = event as KeyboardEvent;
    // Ctrl/Cmd/Alt combinations belong to the browser and the page (Ctrl+S, Ctrl+D, ...).
    if (key.ctrlKey || key.metaKey || key.altKey) return;
    const action = KEY_BINDINGS[key.code];
    if (!action) return;
    event.preventDefault();
    pressAction(input, action);
  };
  const onUp = (event: Event): void => {
    const action = KEY_BINDINGS[(event as KeyboardEvent).code];
    if (action) releaseAction(input, action);
  };
  // A key released while the page had no focus never sends keyup; let go of everything.
  const onBlur = (): void => input.held.clear();
  target.addEventListener('keydown', onDown);
  target.addEventListener('keyup', onUp);
  target.addEventListener('blur', onBlur);
  return () => {
    target.removeEventListener('keydown', onDown);
    target.removeEventListener('keyup', onUp);
    target.removeEventListener('blur', onBlur);
  };
}
