// Touch to actions: swipes anywhere over the game ask for a turn, and an on-screen d-pad holds a
// direction for as long as a thumb rests on it. Both write the same actions the keyboard does.

import { pressAction, releaseAction, type Input } from '../ecs/input.js';
import { GhostlightInputError } from '../core/errors.js';
import { claimContainer } from '../ui/containerClaim.js';

export type Direction = 'forward' | 'back' | 'left' | 'right';

/** How far (CSS px) a finger must travel before a swipe counts; less is a tap or a wobble. */
export const SWIPE_MIN_DISTANCE = 24;

/** Containers narrower than this (CSS px) get the d-pad under 'auto' even with a fine pointer. */
export const TOUCHPAD_MAX_AUTO_WIDTH = 480;

/**
 * The direction of a swipe by dx, dy (screen coordinates, y down, CSS px), or null when it
 * travelled less than minDistance. Only the dominant axis counts, because the maze turns on whole directions; an
 * exact diagonal goes to the horizontal axis, so the answer never depends on rounding luck alone.
 */
export function classifySwipe(dx: number, dy: number, minDistance: number): Direction | null {
  for (const [name, value] of [['dx', dx], ['dy', dy]] as const) {
    if (!Number.isFinite(value)) {
      throw new GhostlightInputError(`classifySwipe: ${name} is ${value}; expected a finite distance in CSS px`);
    }
  }
  if (!Number.isFinite(minDistance) || minDistance < 0) {
    throw new GhostlightInputError(`classifySwipe: minDistance is ${minDistance}; expected a finite number of CSS px >= 0`);
  }
  // The straight-line distance, not the dominant axis's: a finger travelling 24 px counts
  // however slanted, and the slant only decides which way.
  if (Math.hypot(dx, dy) < minDistance) return null;
  // Not a swipe at all, even with minDistance 0.
  if (dx === 0 && dy === 0) return null;
  if (Math.abs(dx) >= Math.abs(dy)) return dx > 0 ? 'right' : 'left';
  return dy > 0 ? 'back' : 'forward';
}

export type TouchpadMode = 'auto' | 'always' | 'never';

export const TOUCHPAD_MODES: readonly TouchpadMode[] = ['auto', 'always', 'never'];

/** Whether the d-pad shows, from what the page knows about the device (pure, for tests). */
export function shouldShowTouchpad(mode: TouchpadMode, coarsePointer: boolean, containerWidth: number): boolean {
  if (mode === 'always') return true;
  if (mode === 'never') return false;
  return coarsePointer || containerWidth < TOUCHPAD_MAX_AUTO_WIDTH;
}

const PAD_BUTTONS: readonly { direction: Direction; label: string; symbol: string; row: number; column: number }[] = [
  { direction: 'forward', label: 'Move up', symbol: '▲', row: 1, column: 2 },
  { direction: 'left', label: 'Move left', symbol: '◀', row: 2, column: 1 },
  { direction: 'right', label: 'Move right', symbol: '▶', row: 2, column: 3 },
  { direction: 'back', label: 'Move down', symbol: '▼', row: 3, column: 2 },
];

/** Apple's and Google's guidance put a comfortable thumb target at 44 to 48 CSS px; a bit more. */
const PAD_BUTTON_SIZE_PX = 56;
const PAD_GAP_PX = 4;
/** The pad's side where the container has room: three buttons and two gaps. */
const PAD_SIDE_PX = 3 * PAD_BUTTON_SIZE_PX + 2 * PAD_GAP_PX;
const PAD_MARGIN_PX = 16;

function isTouchLike(event: PointerEvent): boolean {
  return event.pointerType === 'touch' || event.pointerType === 'pen';
}

function buildTouchpad(input: Input): { element: HTMLElement; detach: () => void } {
  const pad = document.createElement('div');
  pad.className = 'ghostlight-touchpad';
  pad.setAttribute('role', 'group');
  pad.setAttribute('aria-label', 'Direction pad');
  // Its full size where the container has room; in a smaller one it shrinks to fit inside, with a
  // smaller margin, so it never covers what lies outside the game (the pad is its own size
  // container, so the arrows shrink with it).
  const margin = `min(${PAD_MARGIN_PX}px, 5%)`;
  const side = `min(${PAD_SIDE_PX}px, calc(100% - 2 * ${margin}))`;
  Object.assign(pad.style, {
    position: 'absolute',
    right: margin,
    bottom: margin,
    height: side,
    maxWidth: `calc(100% - 2 * ${margin})`,
    aspectRatio: '1',
    containerType: 'size',
    boxSizing: 'border-box',
    display: 'grid',
    gridTemplateColumns: 'repeat(3, 1fr)',
    gridTemplateRows: 'repeat(3, 1fr)',
    gap: `min(${PAD_GAP_PX}px, 2cqmin)`,
    touchAction: 'none',
    userSelect: 'none',
    zIndex: '4', // under the menus (5) and the error panel (10): a menu covers the pad
  } satisfies Partial<CSSStyleDeclaration>);

  const cleanups: (() => void)[] = [];
  for (const spec of PAD_BUTTONS) {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'ghostlight-touchpad-button';
    button.dataset.direction = spec.direction;
    button.setAttribute('aria-label', spec.label);
    // For fingers: a keyboard player has the arrow keys, and Tab should not stop four times here.
    button.tabIndex = -1;
    button.textContent = spec.symbol;
    Object.assign(button.style, {
      gridRow: String(spec.row),
      gridColumn: String(spec.column),
      width: '100%',
      height: '100%',
      minWidth: '0',
      minHeight: '0',
      fontSize: 'min(24px, 13cqmin)',
      color: 'rgba(255, 255, 255, 0.85)',
      background: 'rgba(255, 255, 255, 0.15)',
      border: '1px solid rgba(255, 255, 255, 0.35)',
      borderRadius: '12px',
      touchAction: 'none',
      userSelect: 'none',
      padding: '0',
    } satisfies Partial<CSSStyleDeclaration>);

    // Several fingers may rest on one button; it lets go when the last one lifts.
    const pointers = new Set<number>();
    const onDown = (event: PointerEvent): void => {
      event.preventDefault();
      // The container's swipe handler must not also read this finger as a swipe.
      event.stopPropagation();
      pointers.add(event.pointerId);
      pressAction(input, spec.direction);
    };
    const onUp = (event: PointerEvent): void => {
      if (!pointers.delete(event.pointerId)) return;
      if (pointers.size === 0) releaseAction(input, spec.direction);
    };
    button.addEventListener('pointerdown', onDown);
    button.addEventListener('pointerup', onUp);
    button.addEventListener('pointercancel', onUp);
    button.addEventListener('pointerleave', onUp);
    // A long press would otherwise open the context menu on some phones.
    const onContextMenu = (event: Event): void => event.preventDefault();
    button.addEventListener('contextmenu', onContextMenu);
    cleanups.push(() => {
      button.removeEventListener('pointerdown', onDown);
      button.removeEventListener('pointerup', onUp);
      button.removeEventListener('pointercancel', onUp);
      button.removeEventListener('pointerleave', onUp);
      button.removeEventListener('contextmenu', onContextMenu);
      if (pointers.size > 0) releaseAction(input, spec.direction);
      pointers.clear();
    });
    pad.append(button);
  }
  return { element: pad, detach: () => cleanups.forEach((cleanup) => cleanup()) };
}

/**
 * Listens on `container` until the returned function is called, which removes every listener and
 * element added here and puts the container's touch-action and position back.
 *
 * Swipes: a gesture fires once it has travelled SWIPE_MIN_DISTANCE from its anchor (the
 * pointerdown point), as a press and immediate release (the game buffers the turn from `pressed`).
 * The anchor then moves to where it fired, so one finger can steer through several turns without
 * lifting: down, then right, is two turns.
 */
export function attachTouchControls(
  container: HTMLElement,
  input: Input,
  options: { pad: TouchpadMode },
): () => void {
  if (!TOUCHPAD_MODES.includes(options.pad)) {
    throw new GhostlightInputError(
      `attachTouchControls: options.pad is ${JSON.stringify(options.pad)}; expected one of ${TOUCHPAD_MODES.map((mode) => `"${mode}"`).join(', ')}`,
    );
  }
  const previousTouchAction = container.style.touchAction;
  container.style.touchAction = 'none';
  // The d-pad is absolutely positioned against the container.
  const releaseContainer = claimContainer(container);

  const anchors = new Map<number, { x: number; y: number }>();
  const onPointerDown = (event: PointerEvent): void => {
    if (!isTouchLike(event)) return;
    anchors.set(event.pointerId, { x: event.clientX, y: event.clientY });
  };
  const onPointerMove = (event: PointerEvent): void => {
    const anchor = anchors.get(event.pointerId);
    if (!anchor) return;
    const direction = classifySwipe(event.clientX - anchor.x, event.clientY - anchor.y, SWIPE_MIN_DISTANCE);
    if (!direction) return;
    // A held direction (from the d-pad or keyboard) is not released by a swipe's tap of intent.
    if (input.held.has(direction)) {
      input.pressed.add(direction);
    } else {
      pressAction(input, direction);
      releaseAction(input, direction);
    }
    anchors.set(event.pointerId, { x: event.clientX, y: event.clientY });
  };
  const onPointerEnd = (event: PointerEvent): void => {
    anchors.delete(event.pointerId);
  };
  container.addEventListener('pointerdown', onPointerDown);
  container.addEventListener('pointermove', onPointerMove);
  container.addEventListener('pointerup', onPointerEnd);
  container.addEventListener('pointercancel', onPointerEnd);

  let touchpad: { element: HTMLElement; detach: () => void } | null = null;
  const coarseQuery = typeof matchMedia === 'function' ? matchMedia('(pointer: coarse)') : null;
  const updateTouchpad = (): void => {
    const show = shouldShowTouchpad(options.pad, coarseQuery?.matches ?? false, container.clientWidth);
    if (show && !touchpad) {
      touchpad = buildTouchpad(input);
      container.append(touchpad.element);
    } else if (!show && touchpad) {
      touchpad.detach();
      touchpad.element.remove();
      touchpad = null;
    }
  };
  updateTouchpad();

  // Only 'auto' depends on the device; rotating a phone or plugging in a mouse can change it.
  let resizeObserver: ResizeObserver | null = null;
  if (options.pad === 'auto') {
    if (typeof ResizeObserver === 'function') {
      resizeObserver = new ResizeObserver(updateTouchpad);
      resizeObserver.observe(container);
    }
    coarseQuery?.addEventListener?.('change', updateTouchpad);
  }

  return () => {
    container.removeEventListener('pointerdown', onPointerDown);
    container.removeEventListener('pointermove', onPointerMove);
    container.removeEventListener('pointerup', onPointerEnd);
    container.removeEventListener('pointercancel', onPointerEnd);
    resizeObserver?.disconnect();
    if (options.pad === 'auto') coarseQuery?.removeEventListener?.('change', updateTouchpad);
    anchors.clear();
    if (touchpad) {
      touchpad.detach();
      touchpad.element.remove();
      touchpad = null;
    }
    container.style.touchAction = previousTouchAction;
    releaseContainer();
  };
}
