// Gamepads to actions. The Gamepad API has no events for buttons or sticks, so the pads are polled
// once per frame and the difference from the last frame is written into the shared Input.

import { pressAction, releaseAction, type Input } from '../ecs/input.js';

export type GamepadDirection = 'forward' | 'back' | 'left' | 'right';

/** The part of the DOM Gamepad this module reads, so tests can hand it plain objects. */
export interface GamepadLike {
  connected: boolean;
  mapping: string;
  buttons: readonly { pressed: boolean; value: number }[];
  axes: readonly number[];
}

/** Button and axis indices of the W3C "standard" gamepad mapping. */
export const STANDARD_BUTTON = {
  a: 0,
  start: 9,
  dpadUp: 12,
  dpadDown: 13,
  dpadLeft: 14,
  dpadRight: 15,
} as const;

export const STANDARD_AXIS = { leftStickX: 0, leftStickY: 1 } as const;

/**
 * How far the stick must lean before it counts. Half-way keeps worn sticks that rest off centre,
 * and a thumb resting lightly on one, from steering the player.
 */
export const STICK_DEAD_ZONE = 0.5;

/** Analogue buttons (triggers on some pads report d-pad and face buttons as values too). */
const BUTTON_PRESS_THRESHOLD = 0.5;

export function isButtonDown(pad: GamepadLike, index: number): boolean {
  const button = pad.buttons[index];
  if (!button) return false;
  return button.pressed || button.value > BUTTON_PRESS_THRESHOLD;
}

function stickDirection(x: number, y: number): GamepadDirection | null {
  // NaN (some drivers report it for absent axes) must not count as a lean.
  const safeX = Number.isFinite(x) ? x : 0;
  const safeY = Number.isFinite(y) ? y : 0;
  // The maze turns on whole directions, so a diagonal gives only the axis leaned on more; asking
  // for two at once would make the player's turn depend on which one game control reads first.
  if (Math.abs(safeX) >= Math.abs(safeY)) {
    if (Math.abs(safeX) <= STICK_DEAD_ZONE) return null;
    return safeX > 0 ? 'right' : 'left';
  }
  if (Math.abs(safeY) <= STICK_DEAD_ZONE) return null;
  return safeY > 0 ? 'back' : 'forward';
}

/**
 * The directions one pad is asking for: d-pad buttons (each its own direction, so pressing two at
 * once asks for two, like two arrow keys) and the left stick (its dominant axis only).
 *
 * Pads whose mapping is not "standard" (mapping "" — the browser does not know the layout) are
 * read with the same indices, best effort: on most such pads buttons 0 and 9 and axes 0 and 1 are
 * still the main button, start and left stick, and reading something beats ignoring the pad.
 */
export function readGamepadDirections(pad: GamepadLike): Set<GamepadDirection> {
  const directions = new Set<GamepadDirection>();
  if (isButtonDown(pad, STANDARD_BUTTON.dpadUp)) directions.add('forward');
  if (isButtonDown(pad, STANDARD_BUTTON.dpadDown)) directions.add('back');
  if (isButtonDown(pad, STANDARD_BUTTON.dpadLeft)) directions.add('left');
  if (isButtonDown(pad, STANDARD_BUTTON.dpadRight)) directions.add('right');
  const stick = stickDirection(pad.axes[STANDARD_AXIS.leftStickX] ?? 0, pad.axes[STANDARD_AXIS.leftStickY] ?? 0);
  if (stick) directions.add(stick);
  return directions;
}

export interface GamepadCallbacks {
  /** Start was pressed (rising edge, once per press). */
  onPause(): void;
  /** A was pressed (rising edge, once per press). */
  onConfirm(): void;
}

export interface GamepadPoller {
  /** Reads every pad and updates the input; call once per frame, before the systems run. */
  poll(): void;
}

type GamepadSource = () => readonly (GamepadLike | null)[];

function browserGamepads(): readonly (GamepadLike | null)[] {
  // Absent in Node, in old browsers, and in some locked-down contexts (a permissions policy can
  // make getGamepads throw).
  if (typeof navigator === 'undefined' || typeof navigator.getGamepads !== 'function') return [];
  try {
    return navigator.getGamepads() ?? [];
  } catch {
    return [];
  }
}

export function createGamepadPoller(
  input: Input,
  callbacks: GamepadCallbacks,
  getGamepads: GamepadSource = browserGamepads,
): GamepadPoller {
  // What the gamepads pressed and still hold. Only these are ever released here, so an arrow key
  // held on the keyboard survives the stick returning to centre.
  let heldByGamepad = new Set<GamepadDirection>();
  let startWasDown = false;
  let confirmWasDown = false;

  return {
    poll(): void {
      let pads: readonly (GamepadLike | null)[];
      try {
        pads = getGamepads() ?? [];
      } catch {
        pads = [];
      }
      const wanted = new Set<GamepadDirection>();
      let startDown = false;
      let confirmDown = false;
      for (const pad of pads) {
        // Chrome fills the array with nulls for empty slots; a pad unplugged mid-frame reports
        // connected false. Either way, what it held is released below by its absence.
        if (!pad || !pad.connected) continue;
        for (const direction of readGamepadDirections(pad)) wanted.add(direction);
        startDown ||= isButtonDown(pad, STANDARD_BUTTON.start);
        confirmDown ||= isButtonDown(pad, STANDARD_BUTTON.a);
      }

      for (const direction of heldByGamepad) {
        if (!wanted.has(direction)) releaseAction(input, direction);
      }
      const nowHeldByGamepad = new Set<GamepadDirection>();
      for (const direction of wanted) {
        if (heldByGamepad.has(direction)) {
          // Still ours. If something else let go of it meanwhile (the keyboard's blur handler
          // clears everything), hold it again: the pad is still asking for it.
          if (!input.held.has(direction)) pressAction(input, direction);
          nowHeldByGamepad.add(direction);
        } else if (!input.held.has(direction)) {
          pressAction(input, direction);
          nowHeldByGamepad.add(direction);
        }
        // Otherwise the keyboard already holds it: it stays the keyboard's to release. (The Input
        // has no owners, so a key pressed while the pad already holds that direction is the one
        // case this cannot tell apart; the pad's release then lets go of it too.)
      }
      heldByGamepad = nowHeldByGamepad;

      // Edges are over all pads together, so two players mashing start do not pause and resume.
      if (startDown && !startWasDown) callbacks.onPause();
      if (confirmDown && !confirmWasDown) callbacks.onConfirm();
      startWasDown = startDown;
      confirmWasDown = confirmDown;
    },
  };
}
