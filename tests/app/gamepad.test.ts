// Checks the gamepad adapter: the standard mapping's d-pad and left stick, the dead zone and the
// dominant axis, rising edges for start and A, and that the pad only ever releases what it holds.

import { describe, expect, it, vi } from 'vitest';
import { createGamepadPoller, readGamepadDirections, STICK_DEAD_ZONE, type GamepadLike } from '../../src/app/gamepad';
import { createInput, pressAction, releaseAction } from '../../src/ecs/input';

interface PadState {
  buttons?: Record<number, boolean | number>;
  axes?: [number, number];
  connected?: boolean;
  mapping?: string;
}

/** A standard-mapping pad: 17 buttons and 4 axes, with the given buttons down (true, or an analogue value). */
function pad({ buttons = {}, axes = [0, 0], connected = true, mapping = 'standard' }: PadState = {}): GamepadLike {
  return {
    connected,
    mapping,
    buttons: Array.from({ length: 17 }, (_, index) => {
      const state = buttons[index];
      return typeof state === 'number' ? { pressed: false, value: state } : { pressed: state === true, value: state ? 1 : 0 };
    }),
    axes: [...axes, 0, 0],
  };
}

const sorted = (set: Set<string>): string[] => [...set].sort();

describe('readGamepadDirections', () => {
  it('reads nothing from a pad at rest', () => {
    expect(sorted(readGamepadDirections(pad()))).toEqual([]);
  });

  it.each([
    [12, 'forward'],
    [13, 'back'],
    [14, 'left'],
    [15, 'right'],
  ] as const)('maps d-pad button %i to %s', (button, direction) => {
    expect(sorted(readGamepadDirections(pad({ buttons: { [button]: true } })))).toEqual([direction]);
  });

  it('reads two d-pad buttons as two directions, like two arrow keys', () => {
    expect(sorted(readGamepadDirections(pad({ buttons: { 12: true, 15: true } })))).toEqual(['forward', 'right']);
  });

  it('counts a button by its analogue value over 0.5 even when not flagged pressed', () => {
    expect(sorted(readGamepadDirections(pad({ buttons: { 14: 0.75 } })))).toEqual(['left']);
    expect(sorted(readGamepadDirections(pad({ buttons: { 14: 0.5 } })))).toEqual([]);
    expect(sorted(readGamepadDirections(pad({ buttons: { 14: 0.25 } })))).toEqual([]);
  });

  it.each([
    [[1, 0], 'right'],
    [[-1, 0], 'left'],
    [[0, 1], 'back'],
    [[0, -1], 'forward'],
  ] as const)('maps the left stick at %j to %s (y down is back)', (axes, direction) => {
    expect(sorted(readGamepadDirections(pad({ axes: [...axes] })))).toEqual([direction]);
  });

  it('ignores the stick inside the dead zone, boundary included', () => {
    expect(STICK_DEAD_ZONE).toBe(0.5);
    for (const axes of [[0.5, 0], [-0.5, 0], [0, 0.5], [0, -0.5], [0.3, 0.4], [0.49, -0.49]] as [number, number][]) {
      expect(sorted(readGamepadDirections(pad({ axes })))).toEqual([]);
    }
    expect(sorted(readGamepadDirections(pad({ axes: [0.51, 0] })))).toEqual(['right']);
  });

  it('gives only the dominant axis of a diagonal', () => {
    expect(sorted(readGamepadDirections(pad({ axes: [0.9, 0.8] })))).toEqual(['right']);
    expect(sorted(readGamepadDirections(pad({ axes: [-0.6, -0.95] })))).toEqual(['forward']);
    expect(sorted(readGamepadDirections(pad({ axes: [0.2, 0.7] })))).toEqual(['back']);
  });

  it('combines the d-pad and the stick', () => {
    expect(sorted(readGamepadDirections(pad({ buttons: { 12: true }, axes: [1, 0] })))).toEqual(['forward', 'right']);
  });

  it('ignores the other buttons and the right stick', () => {
    const busy = pad({ buttons: { 0: true, 1: true, 9: true } });
    busy.axes = [0, 0, 1, -1];
    expect(sorted(readGamepadDirections(busy))).toEqual([]);
  });

  it('reads a non-standard pad by the same indices and survives missing buttons, axes and NaN', () => {
    const odd: GamepadLike = { connected: true, mapping: '', buttons: [{ pressed: true, value: 1 }], axes: [-0.9] };
    expect(sorted(readGamepadDirections(odd))).toEqual(['left']);
    expect(sorted(readGamepadDirections({ connected: true, mapping: '', buttons: [], axes: [] }))).toEqual([]);
    expect(sorted(readGamepadDirections({ connected: true, mapping: '', buttons: [], axes: [Number.NaN, 0.9] }))).toEqual(['back']);
  });
});

/** A poller over a mutable list of pads, with counting callbacks. */
function rig(initial: (GamepadLike | null)[] = []) {
  const input = createInput();
  let pads = initial;
  const onPause = vi.fn();
  const onConfirm = vi.fn();
  const poller = createGamepadPoller(input, { onPause, onConfirm }, () => pads);
  return {
    input, onPause, onConfirm, poller,
    set(next: (GamepadLike | null)[]) {
      pads = next;
    },
    /** One frame: poll, then what the frame saw, then clear `pressed` as the pipeline does. */
    frame() {
      poller.poll();
      const seen = { held: sorted(input.held), pressed: sorted(input.pressed) };
      input.pressed.clear();
      return seen;
    },
  };
}

describe('createGamepadPoller', () => {
  it('presses a direction once and holds it while the pad does', () => {
    const r = rig([pad({ axes: [1, 0] })]);
    expect(r.frame()).toEqual({ held: ['right'], pressed: ['right'] });
    expect(r.frame()).toEqual({ held: ['right'], pressed: [] });
    r.set([pad()]);
    expect(r.frame()).toEqual({ held: [], pressed: [] });
  });

  it('switches direction when the stick moves over', () => {
    const r = rig([pad({ axes: [1, 0] })]);
    r.frame();
    r.set([pad({ axes: [0, -1] })]);
    expect(r.frame()).toEqual({ held: ['forward'], pressed: ['forward'] });
  });

  it('unions directions over every connected pad and skips null slots', () => {
    const r = rig([null, pad({ buttons: { 12: true } }), pad({ axes: [-1, 0] })]);
    expect(r.frame().held).toEqual(['forward', 'left']);
  });

  it('ignores pads that report connected false', () => {
    const r = rig([pad({ buttons: { 12: true }, connected: false })]);
    expect(r.frame().held).toEqual([]);
  });

  it('never releases a direction the keyboard holds', () => {
    const r = rig([pad()]);
    pressAction(r.input, 'left');
    r.frame();
    expect(r.input.held.has('left')).toBe(true);
    r.set([pad({ axes: [1, 0] })]);
    r.frame();
    r.set([pad()]);
    r.frame();
    expect(sorted(r.input.held)).toEqual(['left']);
  });

  it('leaves a direction both hold to the keyboard when the pad lets go first', () => {
    const r = rig([pad()]);
    pressAction(r.input, 'left');
    r.set([pad({ axes: [-1, 0] })]);
    r.frame();
    r.set([pad()]);
    r.frame();
    expect(sorted(r.input.held)).toEqual(['left']);
  });

  it('takes over a direction when the keyboard lets go while the pad still asks for it', () => {
    const r = rig([pad()]);
    pressAction(r.input, 'left');
    r.set([pad({ axes: [-1, 0] })]);
    r.frame();
    releaseAction(r.input, 'left');
    expect(r.frame().held).toEqual(['left']);
    r.set([pad()]);
    expect(r.frame().held).toEqual([]);
  });

  it('holds again what something else cleared while the pad still asks (keyboard blur)', () => {
    const r = rig([pad({ buttons: { 15: true } })]);
    r.frame();
    r.input.held.clear();
    expect(r.frame().held).toEqual(['right']);
  });

  it('releases what a pad held when it disconnects or vanishes', () => {
    const r = rig([pad({ buttons: { 13: true } })]);
    expect(r.frame().held).toEqual(['back']);
    r.set([pad({ buttons: { 13: true }, connected: false })]);
    expect(r.frame().held).toEqual([]);

    r.set([pad({ buttons: { 13: true } })]);
    expect(r.frame().held).toEqual(['back']);
    r.set([null]);
    expect(r.frame().held).toEqual([]);

    r.set([pad({ buttons: { 13: true } })]);
    expect(r.frame().held).toEqual(['back']);
    r.set([]);
    expect(r.frame().held).toEqual([]);
  });

  it('keeps a direction held by a second pad when the first disconnects', () => {
    const r = rig([pad({ buttons: { 12: true } }), pad({ buttons: { 12: true } })]);
    r.frame();
    r.set([null, pad({ buttons: { 12: true } })]);
    expect(r.frame()).toEqual({ held: ['forward'], pressed: [] });
  });

  it('fires onPause on the rising edge of start only', () => {
    const r = rig([pad({ buttons: { 9: true } })]);
    r.frame();
    r.frame();
    r.frame();
    expect(r.onPause).toHaveBeenCalledTimes(1);
    r.set([pad()]);
    r.frame();
    r.set([pad({ buttons: { 9: true } })]);
    r.frame();
    expect(r.onPause).toHaveBeenCalledTimes(2);
    expect(r.onConfirm).not.toHaveBeenCalled();
  });

  it('fires onConfirm on the rising edge of A only, analogue values included', () => {
    const r = rig([pad({ buttons: { 0: 0.9 } })]);
    r.frame();
    r.frame();
    expect(r.onConfirm).toHaveBeenCalledTimes(1);
    r.set([pad({ buttons: { 0: 0.2 } })]);
    r.frame();
    r.set([pad({ buttons: { 0: true } })]);
    r.frame();
    expect(r.onConfirm).toHaveBeenCalledTimes(2);
    expect(r.onPause).not.toHaveBeenCalled();
  });

  it('treats start on two pads as one press until both let go', () => {
    const r = rig([pad({ buttons: { 9: true } }), pad()]);
    r.frame();
    r.set([pad({ buttons: { 9: true } }), pad({ buttons: { 9: true } })]);
    r.frame();
    r.set([pad(), pad({ buttons: { 9: true } })]);
    r.frame();
    expect(r.onPause).toHaveBeenCalledTimes(1);
  });

  it('does not touch actions other than directions', () => {
    const r = rig([pad({ buttons: { 0: true, 9: true } })]);
    pressAction(r.input, 'toggleCamera');
    pressAction(r.input, 'up');
    r.frame();
    r.set([pad()]);
    r.frame();
    expect(sorted(r.input.held)).toEqual(['toggleCamera', 'up']);
  });

  it('does nothing, and does not throw, without a Gamepad API or when getGamepads throws', () => {
    const input = createInput();
    const callbacks = { onPause: vi.fn(), onConfirm: vi.fn() };
    expect(() => createGamepadPoller(input, callbacks).poll()).not.toThrow();
    const throwing = createGamepadPoller(input, callbacks, () => {
      throw new DOMException('not allowed', 'SecurityError');
    });
    expect(() => throwing.poll()).not.toThrow();
    expect(input.held.size).toBe(0);
    expect(callbacks.onPause).not.toHaveBeenCalled();
  });
});
