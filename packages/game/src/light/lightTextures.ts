/**
 * The light's gradients, painted once into canvases: the beam (radial falloff × soft angular edges) and a round
 * glow. Opaque black where there is no light, so that drawing them additively adds nothing there.
 */
import { Texture } from 'pixi.js';
import { beamIntensity } from './beamProfile';

/** Warm yellow-white of the beam's core, 0–255 per channel. */
const BEAM_RGB = [255, 222, 164] as const;

function paint(
  size: number,
  shade: (x: number, y: number, rgba: Uint8ClampedArray, i: number) => void,
): Texture {
  const canvas = document.createElement('canvas');
  canvas.width = size;
  canvas.height = size;
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('lightTextures: no 2D canvas context to paint the light into');
  const image = ctx.createImageData(size, size);
  const data = image.data;
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const i = (y * size + x) * 4;
      // Pixel centres in [−1, 1]².
      shade(((x + 0.5) / size) * 2 - 1, ((y + 0.5) / size) * 2 - 1, data, i);
      data[i + 3] = 255;
    }
  }
  ctx.putImageData(image, 0, 0);
  return Texture.from(canvas);
}

/**
 * The beam, pointing along +x from the centre of a `size`² texture whose half-side is the reach; `halfWidth`
 * (radians) is where the beam's sides reach 0.
 */
export function createBeamTexture(size: number, halfWidth: number): Texture {
  return paint(size, (x, y, rgba, i) => {
    const r = Math.hypot(x, y);
    const v = beamIntensity(r, Math.abs(Math.atan2(y, x)) / halfWidth);
    rgba[i] = BEAM_RGB[0] * v;
    rgba[i + 1] = BEAM_RGB[1] * v;
    rgba[i + 2] = BEAM_RGB[2] * v;
  });
}

/** A white round glow, full at the centre of a `size`² texture and 0 at its inscribed circle; tint it. */
export function createGlowTexture(size: number): Texture {
  return paint(size, (x, y, rgba, i) => {
    const r = Math.hypot(x, y);
    const v = r >= 1 ? 0 : (1 - r) ** 1.5 * 255;
    rgba[i] = v;
    rgba[i + 1] = v;
    rgba[i + 2] = v;
  });
}
