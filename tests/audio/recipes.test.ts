// Checks the sound recipes as data: every note audible, never over full gain, long enough for its
// click-free envelope, sorted by start, and each sound the length and shape its name promises.

import { describe, expect, it } from 'vitest';
import {
  ATTACK_SECONDS, RELEASE_SECONDS, SOUND_NAMES, SOUND_RECIPES, midiToFrequency, recipeDuration, type SoundName,
} from '../../src/audio/recipes';

const WAVEFORMS = ['sine', 'square', 'sawtooth', 'triangle'];

describe('midiToFrequency', () => {
  it('puts A4 at 440 Hz and an octave at double', () => {
    expect(midiToFrequency(69)).toBe(440);
    expect(midiToFrequency(81)).toBeCloseTo(880, 9);
    expect(midiToFrequency(72)).toBeCloseTo(523.251, 3);
  });
});

describe('SOUND_RECIPES', () => {
  it('has a recipe for every sound name and nothing else', () => {
    expect(Object.keys(SOUND_RECIPES).sort()).toEqual([...SOUND_NAMES].sort());
    expect([...SOUND_NAMES].sort()).toEqual(['death', 'ghostEaten', 'levelComplete', 'pellet', 'power']);
  });

  describe.each(SOUND_NAMES.map((name) => [name] as [SoundName]))('%s', (name) => {
    const recipe = SOUND_RECIPES[name];

    it('has at least one note, sorted by start, the first at 0', () => {
      expect(recipe.length).toBeGreaterThan(0);
      expect(recipe[0]?.start).toBe(0);
      const starts = recipe.map((note) => note.start);
      expect(starts).toEqual([...starts].sort((a, b) => a - b));
    });

    it('keeps every note audible, no louder than 1 and long enough for its envelope', () => {
      for (const note of recipe) {
        expect(WAVEFORMS).toContain(note.waveform);
        for (const frequency of [note.startFrequency, note.endFrequency]) {
          expect(frequency).toBeGreaterThanOrEqual(20);
          expect(frequency).toBeLessThanOrEqual(20000);
        }
        expect(note.gain).toBeGreaterThan(0);
        expect(note.gain).toBeLessThanOrEqual(1);
        expect(note.start).toBeGreaterThanOrEqual(0);
        expect(note.duration).toBeGreaterThanOrEqual(ATTACK_SECONDS + RELEASE_SECONDS);
      }
    });

    it('never sums past full gain where its notes overlap', () => {
      // The loudest instant is at some note's start: sum the notes sounding then.
      for (const moment of recipe.map((note) => note.start)) {
        const sounding = recipe.filter((note) => note.start <= moment && moment < note.start + note.duration);
        expect(sounding.reduce((sum, note) => sum + note.gain, 0)).toBeLessThanOrEqual(1);
      }
    });

    it('lasts under 1.5 s', () => {
      expect(recipeDuration(recipe)).toBeLessThan(1.5);
    });
  });

  it('makes the pellet a single short blip under 0.1 s', () => {
    expect(SOUND_RECIPES.pellet).toHaveLength(1);
    expect(recipeDuration(SOUND_RECIPES.pellet)).toBeLessThan(0.1);
  });

  it('makes power a rising sweep', () => {
    for (const note of SOUND_RECIPES.power) expect(note.endFrequency).toBeGreaterThan(note.startFrequency * 1.5);
    expect(recipeDuration(SOUND_RECIPES.power)).toBeGreaterThan(0.2);
  });

  it('makes ghostEaten a quick high rising arpeggio', () => {
    const notes = SOUND_RECIPES.ghostEaten;
    expect(notes.length).toBeGreaterThanOrEqual(3);
    expect(recipeDuration(notes)).toBeLessThan(0.4);
    for (const note of notes) expect(note.startFrequency).toBeGreaterThanOrEqual(1000);
    const pitches = notes.map((note) => note.startFrequency);
    expect(pitches).toEqual([...pitches].sort((a, b) => a - b));
    expect(new Set(pitches).size).toBe(pitches.length);
  });

  it('makes death a falling slide of about a second', () => {
    expect(recipeDuration(SOUND_RECIPES.death)).toBeGreaterThanOrEqual(0.8);
    expect(recipeDuration(SOUND_RECIPES.death)).toBeLessThanOrEqual(1.2);
    for (const note of SOUND_RECIPES.death) expect(note.endFrequency).toBeLessThan(note.startFrequency / 2);
  });

  it('makes levelComplete a major arpeggio: root, major third, fifth, octave', () => {
    const notes = SOUND_RECIPES.levelComplete;
    const root = notes[0]?.startFrequency ?? Number.NaN;
    const semitones = notes.map((note) => Math.round(12 * Math.log2(note.startFrequency / root)));
    expect(semitones).toEqual([0, 4, 7, 12]);
    for (const note of notes) expect(note.endFrequency).toBe(note.startFrequency);
    expect(recipeDuration(notes)).toBeGreaterThan(0.4);
    expect(recipeDuration(notes)).toBeLessThan(1.2);
  });

  it('measures a recipe to the end of its last-ending note, not its last-starting one', () => {
    expect(recipeDuration([])).toBe(0);
    expect(
      recipeDuration([
        { start: 0, duration: 1, waveform: 'sine', startFrequency: 440, endFrequency: 440, gain: 0.5 },
        { start: 0.2, duration: 0.1, waveform: 'sine', startFrequency: 440, endFrequency: 440, gain: 0.5 },
      ]),
    ).toBe(1);
  });
});
