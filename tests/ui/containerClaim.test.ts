// claimContainer: the parts of a game laid over one container share one claim on its position, and
// the container is put back exactly as found when the last lets go, in whatever order they do.

import { describe, expect, it, vi } from 'vitest';
import { claimContainer } from '../../src/ui/containerClaim';

/** The little of an element the claim touches: an inline style, a style attribute, a computed position. */
function fakeContainer(options: { position?: string; styleAttribute?: boolean; computed?: string } = {}) {
  const attributes = new Map<string, string>();
  if (options.styleAttribute) attributes.set('style', '');
  let position = options.position ?? '';
  const style = {
    get position() {
      return position;
    },
    set position(value: string) {
      position = value;
      // As a browser does: an inline style written fills the style attribute, an emptied one empties it.
      attributes.set('style', value ? `position: ${value};` : '');
    },
  };
  const element = {
    style,
    hasAttribute: (name: string) => attributes.has(name),
    getAttribute: (name: string) => attributes.get(name) ?? null,
    removeAttribute: (name: string) => attributes.delete(name),
    computed: options.computed ?? 'static',
  };
  return element as unknown as HTMLElement & { computed: string };
}

vi.stubGlobal('getComputedStyle', (element: { computed: string; style: { position: string } }) => ({ position: element.style.position || element.computed }));

describe('claimContainer', () => {
  it('positions a static container while any part holds it, and puts it back exactly, in any release order', () => {
    for (const order of [[0, 1, 2], [2, 1, 0], [1, 0, 2]]) {
      const container = fakeContainer();
      const releases = [claimContainer(container), claimContainer(container), claimContainer(container)];
      expect(container.style.position).toBe('relative');
      for (const [step, index] of order.entries()) {
        releases[index]!();
        expect(container.style.position).toBe(step < 2 ? 'relative' : '');
      }
      // No style attribute before: none after (not style="").
      expect(container.hasAttribute('style')).toBe(false);
    }
  });

  it('leaves a positioned container alone, and a position the page set meanwhile', () => {
    const positioned = fakeContainer({ computed: 'absolute' });
    claimContainer(positioned)();
    expect(positioned.style.position).toBe('');
    const container = fakeContainer({ styleAttribute: true });
    const release = claimContainer(container);
    container.style.position = 'fixed';
    release();
    expect(container.style.position).toBe('fixed');
    expect(container.hasAttribute('style')).toBe(true);
  });

  it('releases once however often a release is called, and claims afresh after the last', () => {
    const container = fakeContainer();
    const first = claimContainer(container);
    const second = claimContainer(container);
    first();
    first();
    expect(container.style.position).toBe('relative');
    second();
    expect(container.style.position).toBe('');
    const again = claimContainer(container);
    expect(container.style.position).toBe('relative');
    again();
    expect(container.style.position).toBe('');
  });
});
