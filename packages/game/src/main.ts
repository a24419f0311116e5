/**
 * Game entry: creates the Pixi application (WebGL by default, `?renderer=canvas` for headless tests) and exposes
 * `window.__game` for end-to-end tests.
 */
import { Application } from 'pixi.js';
import { publishTestApi } from './testApi';

async function main(): Promise<void> {
  const params = new URLSearchParams(location.search);
  const renderer = params.get('renderer') === 'canvas' ? 'canvas' : 'webgl';
  const host = document.getElementById('app');
  if (!host) throw new Error('index.html has no #app element');

  const app = new Application();
  await app.init({
    preference: renderer,
    background: '#000000',
    resizeTo: window,
    resolution: Math.min(window.devicePixelRatio || 1, 2),
    autoDensity: true,
    antialias: true,
  });
  host.appendChild(app.canvas);
  publishTestApi({ ready: true, state: 'title', renderer: app.renderer.name });
}

main().catch((err: unknown) => {
  console.error(err);
});
