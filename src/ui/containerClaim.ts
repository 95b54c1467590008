// The game's parts (canvas, error panel, overlay, touch pad) are laid over their container, which
// needs a positioned box for that. Each part claims the container; the first claim makes a static
// container `relative`, and when the last claim is released the container is put back exactly as it
// was found: its position, and no style attribute if it had none. A position the page set
// meanwhile is the page's and is left alone.

interface Claim {
  count: number;
  /** The inline position before the first claim, and whether there was a style attribute. */
  readonly positionBefore: string;
  readonly hadStyleAttribute: boolean;
  readonly positioned: boolean;
}

const claims = new WeakMap<HTMLElement, Claim>();

function isStatic(container: HTMLElement): boolean {
  return typeof getComputedStyle === 'function' && getComputedStyle(container).position === 'static';
}

/** Claims `container` for a part laid over it; returns the release (calling it twice releases once). */
export function claimContainer(container: HTMLElement): () => void {
  let claim = claims.get(container);
  if (!claim) {
    claim = {
      count: 0,
      positionBefore: container.style.position,
      hadStyleAttribute: typeof container.hasAttribute !== 'function' || container.hasAttribute('style'),
      positioned: isStatic(container),
    };
    if (claim.positioned) container.style.position = 'relative';
    claims.set(container, claim);
  }
  claim.count++;
  let released = false;
  const held = claim;
  return () => {
    if (released) return;
    released = true;
    if (--held.count > 0) return;
    claims.delete(container);
    if (held.positioned && container.style.position === 'relative') container.style.position = held.positionBefore;
    if (!held.hadStyleAttribute && container.getAttribute('style') === '') container.removeAttribute('style');
  };
}
