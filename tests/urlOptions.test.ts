// The page's URL flags: what parses into which option, and the message for each that does not.

import { describe, expect, it } from 'vitest';
import { optionsFromUrl, pageFlagsFromUrl } from '../src/app/urlOptions';

describe('optionsFromUrl', () => {
  it('reads the deterministic flags', () => {
    expect(optionsFromUrl('?deterministic&seed=42&step=0.02&size=160x120')).toEqual({
      deterministic: true,
      seed: 42,
      fixedStep: 0.02,
      size: { width: 160, height: 120 },
    });
    expect(optionsFromUrl('')).toEqual({});
    expect(optionsFromUrl('?deterministic=1')).toEqual({ deterministic: true });
  });

  it.each([
    ['?seed=-1', 'URL flag "seed" is "-1"; expected a whole number from 0 to 4294967295'],
    ['?seed=4294967296', 'URL flag "seed" is "4294967296"; expected a whole number from 0 to 4294967295'],
    ['?step=0', 'URL flag "step" is "0"; expected seconds per frame in (0, 1], like 0.016666'],
    ['?step=', 'URL flag "step" is ""; expected seconds per frame in (0, 1], like 0.016666'],
    ['?size=0x10', 'URL flag "size" is "0x10"; expected WIDTHxHEIGHT in pixels (1 to 8192 each), like 160x120'],
    ['?size=9000x10', 'URL flag "size" is "9000x10"; expected WIDTHxHEIGHT in pixels (1 to 8192 each), like 160x120'],
    ['?deterministic=no', 'URL flag "deterministic" is "no"; expected no value, 1 or true'],
    ['?sede=3', 'URL flag "sede" is "3"; expected one of the flags deterministic, seed, step, size, scene, level, play, sound'],
  ])('%s is refused', (search, message) => {
    expect(() => optionsFromUrl(search)).toThrow(message);
  });
});

describe('pageFlagsFromUrl', () => {
  const BUNDLED = ['levels/level1.txt', 'levels/level2.txt', 'levels/level3.txt'];

  it('plays the bundled levels from the title by default', () => {
    expect(pageFlagsFromUrl('', BUNDLED)).toEqual({ scene: 'maze', levels: BUNDLED, startLevel: 0, skipTitle: false, sound: false, mazeOrigin: { x: 0, z: 0 } });
    expect(pageFlagsFromUrl('?sound', BUNDLED).sound).toBe(true);
    expect(pageFlagsFromUrl('?scene=room', BUNDLED).scene).toBe('room');
    expect(pageFlagsFromUrl('?play', BUNDLED).skipTitle).toBe(true);
  });

  it('starts at a bundled level by name, or plays the files given, in order', () => {
    expect(pageFlagsFromUrl('?level=level2', BUNDLED)).toMatchObject({ levels: BUNDLED, startLevel: 1 });
    expect(pageFlagsFromUrl('?level=levels/level3.txt', BUNDLED)).toMatchObject({ levels: BUNDLED, startLevel: 2 });
    expect(pageFlagsFromUrl('?level=levels/a.txt', BUNDLED)).toMatchObject({ levels: ['levels/a.txt'], startLevel: 0 });
    expect(pageFlagsFromUrl('?level=levels/a.txt,custom/b-2.txt', BUNDLED).levels).toEqual(['levels/a.txt', 'custom/b-2.txt']);
  });

  it('lays the maze where origin says, up to MAX_COORDINATE', () => {
    expect(pageFlagsFromUrl('?origin=1e7,-2.5e7', BUNDLED).mazeOrigin).toEqual({ x: 1e7, z: -2.5e7 });
    expect(pageFlagsFromUrl('?origin=-1e12,1e12', BUNDLED).mazeOrigin).toEqual({ x: -1e12, z: 1e12 });
  });

  it.each([
    ['?scene=hall', 'URL flag "scene" is "hall"; expected "maze" (the game, the default) or "room" (the lit demo room)'],
    ['?level=level9', 'URL flag "level" is "level9"; expected a bundled level (level1, level2, level3), or paths to .txt files separated by commas, like levels/a.txt,levels/b.txt'],
    ['?level=../secret.txt', 'URL flag "level" is "../secret.txt"; expected a bundled level (level1, level2, level3), or paths to .txt files separated by commas, like levels/a.txt,levels/b.txt'],
    ['?level=https://elsewhere.example/x.txt', 'URL flag "level" is "https://elsewhere.example/x.txt"; expected a bundled level'],
    ['?play=later', 'URL flag "play" is "later"; expected no value, 1 or true'],
    ['?sound=loud', 'URL flag "sound" is "loud"; expected no value, 1 or true'],
    ['?origin=1e7', 'URL flag "origin" is "1e7"; expected x,z of the maze\'s centre, each from -1000000000000 to 1000000000000, like 1e7,-2e7'],
    ['?origin=1e7,', 'URL flag "origin" is "1e7,"; expected x,z'],
    ['?origin=2e12,0', 'URL flag "origin" is "2e12,0"; expected x,z'],
    ['?origin=NaN,0', 'URL flag "origin" is "NaN,0"; expected x,z'],
    ['?origin=1,2,3', 'URL flag "origin" is "1,2,3"; expected x,z'],
  ])('%s is refused', (search, message) => {
    expect(() => pageFlagsFromUrl(search, BUNDLED)).toThrow(message);
  });
});
