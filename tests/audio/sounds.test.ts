// Checks the sound board against a fake AudioContext: the context is made lazily and never while
// muted, volume and mute go through the one master gain, voices are capped and restarted, every
// note has a click-free envelope, and a browser without Web Audio gets silence and one warning.

import { afterEach, describe, expect, it, vi } from 'vitest';
import { ATTACK_SECONDS, SOUND_NAMES, SOUND_RECIPES } from '../../src/audio/recipes';
import {
  MAX_VOICES, createSoundBoard, type AudioContextLike, type AudioNodeLike, type AudioParamLike, type GainNodeLike,
  type OscillatorNodeLike,
} from '../../src/audio/sounds';
import { GhostlightInputError } from '../../src/core/errors';

type Automation = [method: string, value: number, time: number];

/** Records automation; setTargetAtTime and ramps are taken as reached at once, which is what tests read. */
class FakeParam implements AudioParamLike {
  readonly automation: Automation[] = [];
  constructor(public value: number) {}
  setValueAtTime(value: number, time: number) {
    this.automation.push(['set', value, time]);
  }
  linearRampToValueAtTime(value: number, time: number) {
    this.automation.push(['linear', value, time]);
  }
  exponentialRampToValueAtTime(value: number, time: number) {
    this.automation.push(['exponential', value, time]);
  }
  setTargetAtTime(target: number, time: number) {
    this.automation.push(['target', target, time]);
    this.value = target;
  }
  cancelScheduledValues(time: number) {
    this.automation.push(['cancel', Number.NaN, time]);
  }
}

class FakeNode implements AudioNodeLike {
  readonly connections: AudioNodeLike[] = [];
  disconnected = false;
  connect(destination: AudioNodeLike) {
    this.connections.push(destination);
    return destination;
  }
  disconnect() {
    this.disconnected = true;
  }
}

class FakeGain extends FakeNode implements GainNodeLike {
  readonly gain = new FakeParam(1);
}

class FakeOscillator extends FakeNode implements OscillatorNodeLike {
  type: OscillatorType = 'sine';
  readonly frequency = new FakeParam(440);
  onended: ((this: never, event: Event) => unknown) | null = null;
  startedAt: number | null = null;
  stoppedAt: number[] = [];
  start(when = 0) {
    this.startedAt = when;
  }
  stop(when = 0) {
    this.stoppedAt.push(when);
  }
}

class FakeContext implements AudioContextLike {
  currentTime = 10;
  state = 'suspended';
  readonly destination = new FakeNode();
  readonly gains: FakeGain[] = [];
  readonly oscillators: FakeOscillator[] = [];
  resumed = 0;
  closed = 0;
  createGain() {
    const gain = new FakeGain();
    this.gains.push(gain);
    return gain;
  }
  createOscillator() {
    const oscillator = new FakeOscillator();
    this.oscillators.push(oscillator);
    return oscillator;
  }
  resume() {
    this.resumed += 1;
    this.state = 'running';
    return Promise.resolve();
  }
  close() {
    this.closed += 1;
    this.state = 'closed';
    return Promise.resolve();
  }
  /** The one gain connected to the destination. */
  get master(): FakeGain {
    const masters = this.gains.filter((gain) => gain.connections.includes(this.destination));
    expect(masters).toHaveLength(1);
    return masters[0] as FakeGain;
  }
}

function rig(options = { volume: 0.5, muted: false }) {
  const contexts: FakeContext[] = [];
  const board = createSoundBoard(options, () => {
    const context = new FakeContext();
    contexts.push(context);
    return context;
  });
  return { board, contexts, context: () => contexts[0] as FakeContext };
}

/** Oscillators not stopped before their own scheduled end, at `time`. */
function soundingAt(context: FakeContext, time: number): FakeOscillator[] {
  return context.oscillators.filter((oscillator) => (oscillator.startedAt ?? Infinity) <= time && Math.min(...oscillator.stoppedAt) > time);
}

afterEach(() => {
  vi.restoreAllMocks();
});

describe('createSoundBoard: the AudioContext', () => {
  it('is not made until it is needed', () => {
    const { contexts } = rig();
    expect(contexts).toHaveLength(0);
  });

  it('is made and resumed by unlock(), once', () => {
    const { board, contexts, context } = rig();
    board.unlock();
    board.unlock();
    expect(contexts).toHaveLength(1);
    expect(context().resumed).toBe(1);
    expect(context().state).toBe('running');
  });

  it('is made by the first play() when unlock() was never called', () => {
    const { board, contexts } = rig();
    board.play('pellet');
    board.play('power');
    expect(contexts).toHaveLength(1);
    expect(board.played).toBe(2);
  });

  it('is never made while muted, by unlock() or play()', () => {
    const { board, contexts } = rig({ volume: 0.5, muted: true });
    board.unlock();
    for (const name of SOUND_NAMES) board.play(name);
    expect(contexts).toHaveLength(0);
    expect(board.played).toBe(0);
  });

  it('is made once unmuted', () => {
    const { board, contexts, context } = rig({ volume: 0.5, muted: true });
    board.play('pellet');
    board.setMuted(false);
    board.play('pellet');
    expect(contexts).toHaveLength(1);
    expect(context().master.gain.value).toBe(0.5);
    expect(board.played).toBe(1);
  });

  it('is closed by destroy(), after which every call does nothing', () => {
    const { board, contexts, context } = rig();
    board.play('death');
    board.destroy();
    board.destroy();
    expect(context().closed).toBe(1);
    board.play('pellet');
    board.unlock();
    board.setMuted(false);
    board.setVolume(1);
    expect(contexts).toHaveLength(1);
    expect(board.played).toBe(1);
  });

  it('closes nothing when destroyed before any context was made', () => {
    const { board, contexts } = rig();
    board.destroy();
    board.play('pellet');
    expect(contexts).toHaveLength(0);
  });
});

describe('createSoundBoard: volume and mute', () => {
  it('sets the master gain to the volume when the context is made', () => {
    const { board, context } = rig({ volume: 0.3, muted: false });
    board.unlock();
    expect(context().master.gain.value).toBe(0.3);
  });

  it('applies setVolume to the master gain, smoothly', () => {
    const { board, context } = rig();
    board.unlock();
    board.setVolume(0.8);
    expect(context().master.gain.value).toBe(0.8);
    expect(context().master.gain.automation.some(([method]) => method === 'target')).toBe(true);
  });

  it('remembers a volume set before the context exists', () => {
    const { board, context } = rig();
    board.setVolume(0.1);
    board.play('pellet');
    expect(context().master.gain.value).toBe(0.1);
  });

  it('silences the master gain on mute, skips sounds, and restores the volume on unmute', () => {
    const { board, context } = rig({ volume: 0.7, muted: false });
    board.play('pellet');
    board.setMuted(true);
    expect(context().master.gain.value).toBe(0);
    const oscillators = context().oscillators.length;
    board.play('power');
    expect(context().oscillators).toHaveLength(oscillators);
    board.setVolume(0.4);
    expect(context().master.gain.value).toBe(0);
    board.setMuted(false);
    expect(context().master.gain.value).toBe(0.4);
  });

  it('fades out what is playing when muted', () => {
    const { board, context } = rig();
    board.play('death');
    board.setMuted(true);
    for (const oscillator of context().oscillators) expect(Math.min(...oscillator.stoppedAt)).toBeLessThan(10.1);
  });

  it.each([-0.1, 1.01, Number.NaN, Number.POSITIVE_INFINITY])('refuses volume %s with a GhostlightInputError', (volume) => {
    const { board } = rig();
    expect(() => board.setVolume(volume)).toThrow(GhostlightInputError);
    expect(() => board.setVolume(volume)).toThrow(/SoundBoard\.setVolume: volume is .*; expected a number from 0 to 1/);
    expect(() => createSoundBoard({ volume, muted: false }, () => new FakeContext())).toThrow(/createSoundBoard: volume/);
  });

  it('refuses a muted that is not a boolean', () => {
    const { board } = rig();
    expect(() => board.setMuted('yes' as unknown as boolean)).toThrow(/SoundBoard\.setMuted: muted is yes; expected true or false/);
  });

  it('accepts the ends of the volume range', () => {
    const { board, context } = rig({ volume: 0, muted: false });
    board.unlock();
    expect(context().master.gain.value).toBe(0);
    board.setVolume(1);
    expect(context().master.gain.value).toBe(1);
  });
});

describe('createSoundBoard: playing', () => {
  it.each(SOUND_NAMES.map((name) => [name]))('plays %s as one oscillator and one envelope gain per note, through a voice gain', (name) => {
    const { board, context } = rig();
    board.play(name);
    const recipe = SOUND_RECIPES[name];
    // master + voice + one envelope per note
    expect(context().gains).toHaveLength(2 + recipe.length);
    expect(context().oscillators).toHaveLength(recipe.length);
    expect(board.played).toBe(1);
    const [master, voice, ...envelopes] = context().gains as [FakeGain, FakeGain, ...FakeGain[]];
    expect(voice.connections).toEqual([master]);
    context().oscillators.forEach((oscillator, index) => {
      const note = recipe[index];
      const envelope = envelopes[index] as FakeGain;
      if (!note) throw new Error('missing note');
      expect(oscillator.type).toBe(note.waveform);
      expect(oscillator.connections).toEqual([envelope]);
      expect(envelope.connections).toEqual([voice]);
      expect(oscillator.startedAt).toBe(10 + note.start);
      expect(oscillator.stoppedAt).toEqual([10 + note.start + note.duration]);
      expect(oscillator.frequency.automation[0]).toEqual(['set', note.startFrequency, 10 + note.start]);
      if (note.endFrequency !== note.startFrequency) {
        expect(oscillator.frequency.automation).toContainEqual(['exponential', note.endFrequency, 10 + note.start + note.duration]);
      }
    });
  });

  it('gives every note an envelope from 0, up to its gain, back to 0 at its end (no clicks)', () => {
    const { board, context } = rig();
    board.play('levelComplete');
    const envelopes = context().gains.slice(2);
    SOUND_RECIPES.levelComplete.forEach((note, index) => {
      const automation = (envelopes[index] as FakeGain).gain.automation;
      const begin = 10 + note.start;
      expect(automation[0]).toEqual(['set', 0, begin]);
      expect(automation[1]).toEqual(['linear', note.gain, begin + ATTACK_SECONDS]);
      expect(automation.at(-1)).toEqual(['linear', 0, begin + note.duration]);
      expect(Math.max(...automation.map(([, value]) => value))).toBeLessThanOrEqual(note.gain);
    });
  });

  it('restarts a sound played again while it still plays, rather than stacking it', () => {
    const { board, context } = rig();
    board.play('pellet');
    const first = context().oscillators[0] as FakeOscillator;
    context().currentTime = 10.02;
    board.play('pellet');
    expect(board.played).toBe(2);
    // The first is faded out quickly, not cut.
    expect(Math.min(...first.stoppedAt)).toBeCloseTo(10.02 + 0.015, 9);
    expect(soundingAt(context(), 10.04)).toHaveLength(1);
  });

  it('counts a restarted sound as one voice, so rapid pellets never push out a longer sound', () => {
    const { board, context } = rig();
    board.play('death');
    for (let index = 1; index <= MAX_VOICES + 2; index += 1) {
      context().currentTime = 10 + index * 0.01;
      board.play('pellet');
    }
    const deathOscillators = context().oscillators.slice(0, SOUND_RECIPES.death.length);
    for (const oscillator of deathOscillators) expect(oscillator.stoppedAt).toEqual([10 + SOUND_RECIPES.death[0]!.duration]);
  });

  it('does not cut a sound that already ended', () => {
    const { board, context } = rig();
    board.play('pellet');
    const first = context().oscillators[0] as FakeOscillator;
    context().currentTime = 11;
    board.play('pellet');
    expect(first.stoppedAt).toHaveLength(1);
  });

  it(`keeps at most ${MAX_VOICES} sounds at once, fading out the oldest`, () => {
    const { board, context } = rig();
    const names = ['death', 'power', 'levelComplete', 'ghostEaten', 'pellet'] as const;
    board.unlock();
    names.forEach((name, index) => {
      context().currentTime = 10 + index * 0.001;
      board.play(name);
    });
    expect(board.played).toBe(names.length);
    // The oldest, death, fades out as the fifth starts (at 10.004) instead of running a second.
    const deathOscillators = context().oscillators.slice(0, SOUND_RECIPES.death.length);
    for (const oscillator of deathOscillators) expect(Math.min(...oscillator.stoppedAt)).toBeCloseTo(10.004 + 0.015, 9);
    const voiceOf = (oscillator: FakeOscillator) => (oscillator.connections[0] as FakeGain).connections[0];
    const playingVoices = new Set(soundingAt(context(), 10.02).map(voiceOf));
    expect(playingVoices.size).toBe(MAX_VOICES);
    for (const oscillator of deathOscillators) expect(playingVoices.has(voiceOf(oscillator))).toBe(false);
  });

  it('disconnects a note’s nodes when its oscillator ends', () => {
    const { board, context } = rig();
    board.play('pellet');
    const oscillator = context().oscillators[0] as FakeOscillator;
    const envelope = context().gains[2] as FakeGain;
    expect(oscillator.disconnected).toBe(false);
    oscillator.onended?.call(undefined as never, new Event('ended'));
    expect(oscillator.disconnected).toBe(true);
    expect(envelope.disconnected).toBe(true);
  });

  it('refuses a sound that does not exist', () => {
    const { board } = rig();
    expect(() => board.play('boing' as never)).toThrow(GhostlightInputError);
    expect(() => board.play('boing' as never)).toThrow(/"boing" does not exist; expected one of pellet, power/);
  });
});

describe('createSoundBoard: without Web Audio', () => {
  it('makes every call a no-op with one console.warn when the constructor throws', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => undefined);
    let attempts = 0;
    const board = createSoundBoard({ volume: 0.5, muted: false }, () => {
      attempts += 1;
      throw new ReferenceError('AudioContext is not defined');
    });
    expect(() => {
      board.unlock();
      for (const name of SOUND_NAMES) board.play(name);
      board.setVolume(0.9);
      board.setMuted(true);
      board.setMuted(false);
      board.play('pellet');
      board.destroy();
    }).not.toThrow();
    expect(attempts).toBe(1);
    expect(board.played).toBe(0);
    expect(warn).toHaveBeenCalledTimes(1);
    expect(String(warn.mock.calls[0]?.[0])).toMatch(/Web Audio.*AudioContext is not defined/);
  });

  it('uses the browser’s AudioContext by default, and copes with there being none (Node)', () => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => undefined);
    const board = createSoundBoard({ volume: 0.5, muted: false });
    board.play('pellet');
    board.play('pellet');
    expect(board.played).toBe(0);
    expect(warn).toHaveBeenCalledTimes(1);
  });

  it('uses a global AudioContext when there is one', () => {
    const made: FakeContext[] = [];
    vi.stubGlobal('AudioContext', function AudioContext() {
      const context = new FakeContext();
      made.push(context);
      return context;
    });
    try {
      const board = createSoundBoard({ volume: 0.5, muted: false });
      board.play('pellet');
      expect(made).toHaveLength(1);
      expect(board.played).toBe(1);
    } finally {
      vi.unstubAllGlobals();
    }
  });
});
