// Shows why the game is not running, in place of the canvas: never a blank page. A notice is the
// same for a pause the game comes back from by itself (a lost context), announced politely.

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
