// Plays the sound recipes (src/audio/recipes.ts) through the Web Audio API.
//
// Browsers refuse to start audio before the player has interacted with the page, so the
// AudioContext is made lazily: at unlock() (call it from a click or key handler) or at the first
// sound. It is never made while muted, so a player who muted the game never gets one at all.

import { GhostlightInputError } from '../core/errors.js';
import { ATTACK_SECONDS, RELEASE_SECONDS, SOUND_RECIPES, type SoundName, type SoundNote } from './recipes.js';

export type { SoundName } from './recipes.js';

// The parts of the Web Audio API used here, so tests can pass a small fake context.
export interface AudioParamLike {
  value: number;
  setValueAtTime(value: number, time: number): unknown;
  linearRampToValueAtTime(value: number, time: number): unknown;
  exponentialRampToValueAtTime(value: number, time: number): unknown;
  setTargetAtTime(target: number, time: number, timeConstant: number): unknown;
  cancelScheduledValues(time: number): unknown;
}

export interface AudioNodeLike {
  connect(destination: AudioNodeLike): unknown;
  disconnect(): void;
}

export interface GainNodeLike extends AudioNodeLike {
  readonly gain: AudioParamLike;
}

export interface OscillatorNodeLike extends AudioNodeLike {
  type: OscillatorType;
  readonly frequency: AudioParamLike;
  onended: ((this: never, event: Event) => unknown) | null;
  start(when?: number): void;
  stop(when?: number): void;
}

export interface AudioContextLike {
  readonly currentTime: number;
  readonly state: string;
  readonly destination: AudioNodeLike;
  createGain(): GainNodeLike;
  createOscillator(): OscillatorNodeLike;
  resume(): Promise<void>;
  close(): Promise<void>;
}

export interface SoundBoard {
  /** Starts the named sound now; does nothing while muted, after destroy(), or without Web Audio. */
  play(name: SoundName): void;
  /** Master volume, 0 to 1 (a GhostlightInputError otherwise). */
  setVolume(volume: number): void;
  setMuted(muted: boolean): void;
  /** Makes or resumes the AudioContext; call it from a user gesture so the browser lets it run. */
  unlock(): void;
  /** Stops every sound and closes the AudioContext; the board stays silent from then on. */
  destroy(): void;
  /** How many sounds were started (for tests and instruments). */
  readonly played: number;
}

/**
 * At most this many sounds at once. Past it, the oldest still playing is faded out: the newest
 * sound is the one about what the player just did.
 */
export const MAX_VOICES = 4;

/** How quickly a stopped voice or a volume change fades, in seconds: fast, but never a click. */
const FADE_SECONDS = 0.015;

interface Voice {
  readonly name: SoundName;
  readonly gain: GainNodeLike;
  readonly oscillators: readonly OscillatorNodeLike[];
  readonly endTime: number;
}

function checkVolume(where: string, volume: unknown): number {
  if (typeof volume !== 'number' || !Number.isFinite(volume) || volume < 0 || volume > 1) {
    throw new GhostlightInputError(`${where}: volume is ${String(volume)}; expected a number from 0 to 1`);
  }
  return volume;
}

function checkMuted(where: string, muted: unknown): boolean {
  if (typeof muted !== 'boolean') {
    throw new GhostlightInputError(`${where}: muted is ${String(muted)}; expected true or false`);
  }
  return muted;
}

function browserAudioContext(): AudioContextLike {
  // Safari before 14.1 only has the prefixed constructor.
  const scope = globalThis as { AudioContext?: typeof AudioContext; webkitAudioContext?: typeof AudioContext };
  const Constructor = scope.AudioContext ?? scope.webkitAudioContext;
  if (!Constructor) throw new Error('this browser has no Web Audio API (AudioContext)');
  return new Constructor();
}

/** Schedules one note: an oscillator through its own envelope gain into the voice's gain. */
function scheduleNote(context: AudioContextLike, note: SoundNote, startTime: number, into: GainNodeLike): OscillatorNodeLike {
  const oscillator = context.createOscillator();
  const envelope = context.createGain();
  const begin = startTime + note.start;
  const end = begin + note.duration;
  oscillator.type = note.waveform;
  oscillator.frequency.setValueAtTime(note.startFrequency, begin);
  if (note.endFrequency !== note.startFrequency) {
    oscillator.frequency.exponentialRampToValueAtTime(note.endFrequency, end);
  }
  envelope.gain.value = 0;
  envelope.gain.setValueAtTime(0, begin);
  envelope.gain.linearRampToValueAtTime(note.gain, begin + ATTACK_SECONDS);
  envelope.gain.setValueAtTime(note.gain, Math.max(begin + ATTACK_SECONDS, end - RELEASE_SECONDS));
  envelope.gain.linearRampToValueAtTime(0, end);
  oscillator.connect(envelope);
  envelope.connect(into);
  oscillator.onended = () => {
    oscillator.disconnect();
    envelope.disconnect();
  };
  oscillator.start(begin);
  oscillator.stop(end);
  return oscillator;
}

export function createSoundBoard(
  options: { volume: number; muted: boolean },
  createContext: () => AudioContextLike = browserAudioContext,
): SoundBoard {
  let volume = checkVolume('createSoundBoard', options.volume);
  let muted = checkMuted('createSoundBoard', options.muted);
  let context: AudioContextLike | null = null;
  let master: GainNodeLike | null = null;
  let unavailable = false;
  let destroyed = false;
  let played = 0;
  let voices: Voice[] = [];

  const resume = (audio: AudioContextLike): void => {
    // Rejected outside a user gesture; the next unlock() from one will succeed.
    if (audio.state === 'suspended') audio.resume().catch(() => undefined);
  };

  /** The context, made on first need; null while muted, after destroy() or without Web Audio. */
  const audioContext = (): { audio: AudioContextLike; output: GainNodeLike } | null => {
    if (destroyed || unavailable || muted) return null;
    if (context && master) return { audio: context, output: master };
    try {
      const audio = createContext();
      const output = audio.createGain();
      output.gain.value = volume;
      output.connect(audio.destination);
      context = audio;
      master = output;
      return { audio, output };
    } catch (error) {
      unavailable = true;
      console.warn(`Ghostlight: sound is off, as Web Audio could not start (${error instanceof Error ? error.message : String(error)})`);
      return null;
    }
  };

  const fadeOut = (audio: AudioContextLike, voice: Voice): void => {
    const now = audio.currentTime;
    voice.gain.gain.cancelScheduledValues(now);
    voice.gain.gain.setValueAtTime(voice.gain.gain.value, now);
    voice.gain.gain.linearRampToValueAtTime(0, now + FADE_SECONDS);
    for (const oscillator of voice.oscillators) oscillator.stop(now + FADE_SECONDS);
  };

  const rampMaster = (target: number): void => {
    if (!context || !master) return;
    const now = context.currentTime;
    master.gain.cancelScheduledValues(now);
    master.gain.setTargetAtTime(target, now, FADE_SECONDS / 3);
  };

  return {
    play(name: SoundName): void {
      const recipe = SOUND_RECIPES[name];
      if (!recipe) {
        throw new GhostlightInputError(`SoundBoard.play: sound "${String(name)}" does not exist; expected one of ${Object.keys(SOUND_RECIPES).join(', ')}`);
      }
      const started = audioContext();
      if (!started) return;
      const { audio, output } = started;
      resume(audio);
      const now = audio.currentTime;
      voices = voices.filter((voice) => voice.endTime > now);
      // The same sound again while it still plays (pellets eaten in a row) restarts it rather than
      // stacking copies that would only get louder.
      for (const voice of voices.filter((v) => v.name === name)) fadeOut(audio, voice);
      voices = voices.filter((voice) => voice.name !== name);
      while (voices.length >= MAX_VOICES) {
        const oldest = voices.shift();
        if (oldest) fadeOut(audio, oldest);
      }
      const voiceGain = audio.createGain();
      voiceGain.gain.value = 1;
      voiceGain.connect(output);
      const oscillators = recipe.map((note) => scheduleNote(audio, note, now, voiceGain));
      const endTime = now + recipe.reduce((end, note) => Math.max(end, note.start + note.duration), 0);
      voices.push({ name, gain: voiceGain, oscillators, endTime });
      played += 1;
    },

    setVolume(newVolume: number): void {
      volume = checkVolume('SoundBoard.setVolume', newVolume);
      if (!muted) rampMaster(volume);
    },

    setMuted(newMuted: boolean): void {
      muted = checkMuted('SoundBoard.setMuted', newMuted);
      // A context made before muting stays, silenced; unmuting fades it back in.
      rampMaster(muted ? 0 : volume);
      if (muted && context) {
        for (const voice of voices) fadeOut(context, voice);
        voices = [];
      }
    },

    unlock(): void {
      const started = audioContext();
      if (started) resume(started.audio);
    },

    destroy(): void {
      if (destroyed) return;
      destroyed = true;
      if (context) {
        const closing = context;
        for (const voice of voices) fadeOut(closing, voice);
        closing.close().catch(() => undefined);
      }
      voices = [];
      context = null;
      master = null;
    },

    get played(): number {
      return played;
    },
  };
}
