// The game's sound effects as data: each a few oscillator notes or sweeps, synthesised at run time
// (src/audio/sounds.ts plays them), so the game ships no audio files and the sounds can be tested
// without a browser.

export type SoundName = 'pellet' | 'power' | 'ghostEaten' | 'death' | 'levelComplete';

export const SOUND_NAMES: readonly SoundName[] = ['pellet', 'power', 'ghostEaten', 'death', 'levelComplete'];

export type Waveform = 'sine' | 'square' | 'sawtooth' | 'triangle';

/** One oscillator's note: a constant pitch when the two frequencies match, else a sweep. */
export interface SoundNote {
  /** Seconds after the sound starts. */
  start: number;
  /** Seconds, envelope included. */
  duration: number;
  waveform: Waveform;
  /** Hz at `start`. */
  startFrequency: number;
  /** Hz at `start + duration`; the pitch glides exponentially, so a sweep sounds even. */
  endFrequency: number;
  /** Peak gain of this note before the master volume, 0 to 1. */
  gain: number;
}

export type SoundRecipe = readonly SoundNote[];

/**
 * Every note fades in over ATTACK_SECONDS and out over RELEASE_SECONDS: starting or stopping an
 * oscillator at full amplitude is an audible click.
 */
export const ATTACK_SECONDS = 0.005;
export const RELEASE_SECONDS = 0.02;

/** Equal-tempered pitch of a MIDI note number (69 = A4 = 440 Hz). */
export function midiToFrequency(note: number): number {
  return 440 * 2 ** ((note - 69) / 12);
}

const C5 = 72;

function arpeggio(
  startNote: number,
  semitones: readonly number[],
  step: number,
  noteLength: number,
  waveform: Waveform,
  gain: number,
): SoundNote[] {
  return semitones.map((offset, index) => {
    const frequency = midiToFrequency(startNote + offset);
    return { start: index * step, duration: noteLength, waveform, startFrequency: frequency, endFrequency: frequency, gain };
  });
}

// Square and sawtooth waves carry several times the loudness of a sine at the same gain, so their
// gains are lower to keep the five sounds about equally loud.
export const SOUND_RECIPES: Readonly<Record<SoundName, SoundRecipe>> = {
  // Eaten dozens of times a level: short and quiet so it never tires the ear.
  pellet: [{ start: 0, duration: 0.06, waveform: 'square', startFrequency: 660, endFrequency: 880, gain: 0.15 }],
  // The power-up: a rising sweep, doubled an octave down for weight.
  power: [
    { start: 0, duration: 0.45, waveform: 'sawtooth', startFrequency: 220, endFrequency: 880, gain: 0.2 },
    { start: 0, duration: 0.45, waveform: 'triangle', startFrequency: 110, endFrequency: 440, gain: 0.35 },
  ],
  // Eating a ghost: a quick high C major arpeggio up to C7.
  ghostEaten: arpeggio(C5 + 12, [0, 4, 7, 12], 0.05, 0.06, 'square', 0.15),
  // Caught: a slow falling slide, the only long sound.
  death: [
    { start: 0, duration: 1.0, waveform: 'triangle', startFrequency: 440, endFrequency: 55, gain: 0.45 },
    { start: 0, duration: 1.0, waveform: 'square', startFrequency: 445, endFrequency: 56, gain: 0.08 },
  ],
  // The level is cleared: a C major arpeggio, the last note held.
  levelComplete: [
    ...arpeggio(C5, [0, 4, 7], 0.12, 0.14, 'triangle', 0.4),
    { start: 0.36, duration: 0.35, waveform: 'triangle', startFrequency: midiToFrequency(C5 + 12), endFrequency: midiToFrequency(C5 + 12), gain: 0.4 },
  ],
};

/** Seconds from the sound's start to the end of its last note. */
export function recipeDuration(recipe: SoundRecipe): number {
  return recipe.reduce((end, note) => Math.max(end, note.start + note.duration), 0);
}
