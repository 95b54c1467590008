// What stands in the canvas's place: why the game is not running (never a blank page), a notice
// for a pause the game comes back from by itself (a lost context, announced politely), and the
// poster of a game that is not built yet.

function coveringPanel(className: string, role: 'alert' | 'status'): HTMLElement {
  const panel = document.createElement('div');
  panel.className = className;
  panel.setAttribute('role', role);
  Object.assign(panel.style, {
    position: 'absolute', inset: '0', display: 'flex', flexDirection: 'column', justifyContent: 'center',
    padding: '1.5em', background: '#120d18', color: '#f1e9ff', font: '15px/1.5 system-ui, sans-serif',
    whiteSpace: 'pre-wrap', overflow: 'auto', zIndex: '10',
  });
  return panel;
}

export function showErrorPanel(container: HTMLElement, error: unknown): HTMLElement {
  const panel = coveringPanel('ghostlight-error', 'alert');
  const title = document.createElement('strong');
  title.textContent = 'Ghostlight cannot run';
  const message = document.createElement('div');
  message.className = 'ghostlight-error-message';
  message.textContent = error instanceof Error ? `${error.name}: ${error.message}` : String(error);
  panel.append(title, message);
  container.querySelector('.ghostlight-error')?.remove();
  container.append(panel);
  return panel;
}

/** A covering notice the caller removes when what it says is over. */
export function showNotice(container: HTMLElement, text: string): HTMLElement {
  const panel = coveringPanel('ghostlight-notice', 'status');
  panel.textContent = text;
  container.querySelector('.ghostlight-notice')?.remove();
  container.append(panel);
  return panel;
}

/**
 * The still title card of a lazily loaded game, until it is built: text and a gradient, drawn
 * without WebGL. The caller removes it.
 */
export function showPoster(container: HTMLElement): HTMLElement {
  const poster = coveringPanel('ghostlight-poster', 'status');
  Object.assign(poster.style, {
    alignItems: 'center', textAlign: 'center', gap: '0.4em',
    background: 'radial-gradient(circle at 50% 60%, #3a2a5c 0%, #120d18 60%, #06030c 100%)',
  });
  const title = document.createElement('strong');
  title.textContent = 'Ghostlight';
  Object.assign(title.style, { fontSize: '1.8em', letterSpacing: '0.08em', color: '#e4dbff', textShadow: '0 0 0.6em rgba(170, 130, 255, 0.8)' });
  const line = document.createElement('span');
  line.textContent = 'A dark maze, lit by your own light. It loads when it comes into view.';
  line.style.opacity = '0.8';
  poster.append(title, line);
  container.append(poster);
  return poster;
}
