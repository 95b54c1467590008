// Live GL objects in a page, by kind: every WebGL2 create* wrapped to count up and its delete* to
// count down, before anything in the page loads. Read in the page as window.liveGlObjects().

import type { Page } from '@playwright/test';

export const GL_OBJECT_KINDS = ['Buffer', 'VertexArray', 'Program', 'Shader', 'Texture', 'Framebuffer', 'Renderbuffer', 'Query', 'Sampler'] as const;

declare global {
  interface Window {
    liveGlObjects?: () => Record<string, number>;
  }
}

export async function countGlObjects(page: Page): Promise<void> {
  await page.addInitScript((kinds) => {
    const live: Record<string, number> = {};
    const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
    for (const kind of kinds) {
      live[kind] = 0;
      const create = proto[`create${kind}`]!;
      const destroy = proto[`delete${kind}`]!;
      proto[`create${kind}`] = function (this: unknown, ...args: unknown[]) {
        const made = create.apply(this, args);
        if (made) live[kind]!++;
        return made;
      };
      proto[`delete${kind}`] = function (this: unknown, ...args: unknown[]) {
        if (args[0]) live[kind]!--;
        return destroy.apply(this, args);
      };
    }
    window.liveGlObjects = () => ({ ...live });
  }, GL_OBJECT_KINDS);
}
