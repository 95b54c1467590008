// The top bar over the canvas: score, lives, level, pellets left. Set every frame, so it writes to
// the DOM only what changed since the last call. It never takes pointer or touch input.

export interface HudValues {
  score: number;
  lives: number;
  level: number;
  levelCount: number;
  levelName: string;
  pelletsLeft: number;
}

/** A count as digits only (no separators, no sign): tests and screen readers read it as is. */
export function formatCount(value: number): string {
  return Number.isFinite(value) ? String(Math.max(0, Math.floor(value))) : '0';
}

/** Up to five hearts, then one heart and the count; an empty heart for none. */
export function formatLives(lives: number): string {
  const count = Number(formatCount(lives));
  if (count === 0) return '♡';
  return count <= 5 ? '♥'.repeat(count) : `♥×${count}`;
}

export function livesLabel(lives: number): string {
  const count = Number(formatCount(lives));
  return `${count} ${count === 1 ? 'life' : 'lives'}`;
}

export function formatLevel(level: number, levelCount: number, levelName: string): string {
  const position = `${formatCount(level)} / ${formatCount(levelCount)}`;
  return levelName ? `${position} · ${levelName}` : position;
}

export interface Hud {
  readonly element: HTMLElement;
  set(values: HudValues): void;
}

export function createHud(): Hud {
  const element = document.createElement('div');
  element.className = 'ghostlight-hud';

  const item = (key: string, label: string | null): HTMLElement => {
    const wrapper = document.createElement('div');
    wrapper.className = 'ghostlight-hud-item';
    // What a compact HUD keeps or leaves out (styles.ts).
    wrapper.setAttribute('data-hud-item', key);
    if (label !== null) {
      const name = document.createElement('span');
      name.className = 'ghostlight-hud-label';
      name.textContent = label;
      wrapper.append(name);
    }
    const value = document.createElement('span');
    value.className = 'ghostlight-hud-value';
    value.setAttribute('data-hud', key);
    wrapper.append(value);
    element.append(wrapper);
    return value;
  };
  const score = item('score', 'Score');
  const lives = item('lives', null);
  lives.setAttribute('role', 'img');
  const level = item('level', 'Level');
  const pellets = item('pellets', 'Pellets');

  // The values each element shows now (NaN before the first set, so the first set writes all).
  // Compared as numbers and names first, so a frame where nothing changed formats no strings.
  const shown = { score: NaN, lives: NaN, level: NaN, levelCount: NaN, levelName: '', pelletsLeft: NaN };

  return {
    element,
    set(values) {
      if (values.score !== shown.score) score.textContent = formatCount(values.score);
      if (values.lives !== shown.lives) {
        lives.textContent = formatLives(values.lives);
        lives.setAttribute('aria-label', livesLabel(values.lives));
        lives.setAttribute('data-value', formatCount(values.lives));
      }
      if (values.level !== shown.level || values.levelCount !== shown.levelCount || values.levelName !== shown.levelName) {
        level.textContent = formatLevel(values.level, values.levelCount, values.levelName);
      }
      if (values.pelletsLeft !== shown.pelletsLeft) pellets.textContent = formatCount(values.pelletsLeft);
      Object.assign(shown, values);
    },
  };
}
