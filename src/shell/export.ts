import type { GLView } from '../gl/view.ts';

/**
 * The panel's WebGL views as one PNG, side by side, exactly as drawn (read back from the
 * drawing buffer, not re-rendered at another size). Null when no view can draw.
 */
export async function viewsToPng(views: Iterable<GLView>): Promise<Blob | null> {
  const frames = [];
  for (const v of views) {
    const px = v.readPixels();
    if (px) frames.push(px);
  }
  if (!frames.length) return null;
  const gap = frames.length > 1 ? 8 : 0;
  const width = frames.reduce((s, f) => s + f.width, 0) + gap * (frames.length - 1);
  const height = Math.max(...frames.map((f) => f.height));
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  if (!ctx) return null;
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, height);
  let x = 0;
  for (const f of frames) {
    ctx.putImageData(new ImageData(new Uint8ClampedArray(f.data.buffer as ArrayBuffer, f.data.byteOffset, f.data.byteLength), f.width, f.height), x, 0);
    x += f.width + gap;
  }
  return new Promise((resolve) => canvas.toBlob((b) => resolve(b), 'image/png'));
}

/** A file name from a panel and its query: "lambert-theta=60.png" without odd characters. */
export function exportName(panel: string, query: string): string {
  const q = query.replace(/[^A-Za-z0-9=.,_-]+/g, '_').slice(0, 80);
  return `${panel}${q ? '-' + q : ''}.png`;
}

/** Offer a blob as a download. */
export function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}
