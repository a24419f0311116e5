/**
 * The game's screens as a DOM overlay above the canvas: title, pause, win, lose and error. DOM text stays sharp
 * at any density, is readable by screen readers, and still works when the renderer could not start.
 */

export type ScreenName = 'title' | 'paused' | 'won' | 'lost' | 'error';

const STYLE = `
.screen { position: fixed; inset: 0; display: flex; flex-direction: column; align-items: center; justify-content: center;
  gap: 1rem; text-align: center; color: #cfd6e0; font-family: system-ui, sans-serif; pointer-events: auto; user-select: none; }
.screen[hidden] { display: none; }
.screen.dim { background: rgba(0, 0, 0, 0.55); }
.screen h1 { font-size: clamp(2rem, 7vw, 4.5rem); letter-spacing: 0.4em; margin: 0 0 0 0.4em; font-weight: 300; color: #e8ecf2; }
.screen p { margin: 0; font-size: 1.05rem; opacity: 0.85; max-width: 46rem; line-height: 1.5; }
.screen .hint { font-size: 0.85rem; opacity: 0.55; }
.screen .detail { font-family: ui-monospace, monospace; font-size: 0.95rem; background: #15181e; color: #ffb4a8;
  padding: 0.8rem 1.1rem; border-radius: 6px; white-space: pre-wrap; text-align: left; user-select: text; }
`;

/**
 * @example
 * const screens = new Screens(document.body, () => game.confirm());
 * screens.show('title');
 * screens.show('error', 'levels/broken.tmj: layers[0].data has 4999 entries, expected width×height = 5000');
 */
export class Screens {
  private readonly root: HTMLDivElement;
  current: ScreenName | null = null;

  /** @param onConfirm called when the player clicks a title, pause, win or lose screen */
  constructor(host: HTMLElement, onConfirm: () => void) {
    if (!document.getElementById('screen-style')) {
      const style = document.createElement('style');
      style.id = 'screen-style';
      style.textContent = STYLE;
      document.head.appendChild(style);
    }
    this.root = document.createElement('div');
    this.root.className = 'screen';
    this.root.hidden = true;
    this.root.addEventListener('pointerdown', (e) => {
      if (this.current !== 'error' && this.current !== null) {
        e.preventDefault();
        onConfirm();
      }
    });
    host.appendChild(this.root);
  }

  /** Shows a screen; `detail` is shown verbatim (the error message, the time taken). */
  show(name: ScreenName, detail = ''): void {
    this.current = name;
    this.root.hidden = false;
    this.root.dataset['screen'] = name;
    this.root.classList.toggle('dim', name !== 'title');
    this.root.replaceChildren();
    const add = (tag: string, text: string, cls?: string): void => {
      const el = document.createElement(tag);
      el.textContent = text;
      if (cls) el.className = cls;
      this.root.appendChild(el);
    };
    switch (name) {
      case 'title':
        add('h1', 'BELOW');
        add('p', 'Find the way out. Something else lives down here.');
        add('p', 'click or press Space to start');
        add('p', 'A/D or ←/→ move · Space jump · W/S climb · mouse aims the flashlight · Esc pauses', 'hint');
        break;
      case 'paused':
        add('h1', 'PAUSED');
        add('p', 'click or press Space to resume');
        break;
      case 'won':
        add('h1', 'OUT');
        add('p', 'You found the way out.');
        if (detail) add('p', detail, 'hint');
        add('p', 'click or press Space to play again');
        break;
      case 'lost':
        add('h1', 'CAUGHT');
        add('p', 'click or press Space to try again');
        break;
      case 'error':
        add('h1', 'ERROR');
        add('p', 'The game cannot start:');
        add('div', detail, 'detail');
        add('p', 'Fix the file (in Tiled or a text editor) and reload the page.', 'hint');
        break;
    }
  }

  hide(): void {
    this.current = null;
    this.root.hidden = true;
    this.root.replaceChildren();
  }
}
