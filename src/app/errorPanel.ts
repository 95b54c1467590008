// Shows why the game is not running, in place of the canvas: never a blank page.

export function showErrorPanel(container: HTMLElement, error: unknown): HTMLElement {
  const panel = document.createElement('div');
  panel.className = 'ghostlight-error';
  panel.setAttribute('role', 'alert');
  Object.assign(panel.style, {
    position: 'absolute', inset: '0', display: 'flex', flexDirection: 'column', justifyContent: 'center',
    padding: '1.5em', background: '#120d18', color: '#f1e9ff', font: '15px/1.5 system-ui, sans-serif',
    whiteSpace: 'pre-wrap', overflow: 'auto', zIndex: '10',
  });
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
