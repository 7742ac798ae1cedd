import type { GLView, Pixels } from '../gl/view.ts';
import type { MountedPanel } from './host.ts';

function pixelsToCanvas(px: Pixels): HTMLCanvasElement {
  const c = document.createElement('canvas');
  c.width = px.width;
  c.height = px.height;
  c.getContext('2d')?.putImageData(new ImageData(new Uint8ClampedArray(px.data.buffer as ArrayBuffer, px.data.byteOffset, px.data.byteLength), px.width, px.height), 0, 0);
  return c;
}

function toPng(canvas: HTMLCanvasElement): Promise<Blob | null> {
  return new Promise((resolve) => canvas.toBlob((b) => resolve(b), 'image/png'));
}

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
  return toPng(canvas);
}

/** The view a slide shows: the primary one (`canvas[data-view][data-primary]`), else the first. */
export function primaryView(views: ReadonlyMap<string, GLView>): GLView | null {
  const all = [...views.values()];
  return all.find((v) => v.canvas.hasAttribute('data-primary') || v.element.hasAttribute('data-primary')) ?? all[0] ?? null;
}

export interface SizedPng {
  blob: Blob;
  width: number;
  height: number;
}

/**
 * One view rendered at a slide's size (GLView.renderAt: really drawn at that drawing-buffer
 * size). The size can come back smaller than asked where the GPU cannot draw that large.
 */
export async function viewAtSize(view: GLView, width: number, height: number): Promise<SizedPng | null> {
  const px = view.renderAt(width, height);
  if (!px) return null;
  const blob = await toPng(pixelsToCanvas(px));
  return blob && { blob, width: px.width, height: px.height };
}

// what an SVG needs written on each element to look the same as an image, without the page's CSS
const SVG_STYLE = ['fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-opacity', 'stroke-dasharray', 'stroke-linecap', 'stroke-linejoin', 'opacity', 'font-size', 'font-weight', 'font-family', 'font-style', 'text-anchor', 'dominant-baseline', 'visibility', 'display', 'paint-order'] as const;

/**
 * An SVG element as a standalone SVG document: the computed styles above inlined on every
 * element (the page's stylesheets do not reach an <img>), sized to `width`×`height` pixels.
 */
export function standaloneSvg(svg: SVGSVGElement, width: number, height: number): string {
  const copy = svg.cloneNode(true) as SVGSVGElement;
  const from = [svg, ...svg.querySelectorAll('*')];
  const to = [copy, ...copy.querySelectorAll('*')];
  from.forEach((el, i) => {
    const target = to[i] as SVGElement | undefined;
    if (!target) return;
    const cs = getComputedStyle(el);
    const style = SVG_STYLE.map((p) => `${p}:${cs.getPropertyValue(p)}`).join(';');
    target.setAttribute('style', style);
  });
  const rect = svg.getBoundingClientRect();
  if (!copy.hasAttribute('viewBox')) copy.setAttribute('viewBox', `0 0 ${rect.width} ${rect.height}`);
  copy.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  copy.setAttribute('width', String(width));
  copy.setAttribute('height', String(height));
  return new XMLSerializer().serializeToString(copy);
}

function loadImage(src: string): Promise<HTMLImageElement | null> {
  return new Promise((resolve) => {
    const img = new Image();
    img.onload = () => resolve(img);
    img.onerror = () => resolve(null);
    img.src = src;
  });
}

/** The first opaque background colour at or above an element (through shadow roots); white. */
export function backgroundOf(el: Element): string {
  for (let e: Element | null = el; e; e = e.parentElement ?? ((e.getRootNode() as ShadowRoot).host ?? null)) {
    const bg = getComputedStyle(e).backgroundColor;
    if (bg && bg !== 'transparent' && !/rgba\(.*,\s*0\)$/.test(bg)) return bg;
  }
  return '#ffffff';
}

/**
 * The figure elements of a panel, wherever the layout put them under its root: WebGL views,
 * plots and diagrams (SVG), in document order (so overlays come after what they lie on).
 * Nested SVGs go with their outermost SVG; tiny icons and hidden elements are left out.
 */
export function figureElements(root: Element): Element[] {
  const out: Element[] = [];
  for (const el of root.querySelectorAll('canvas[data-view], [data-plot], svg')) {
    // a plot's wrapper element stands for the svg inside it
    const target = el instanceof HTMLCanvasElement || el instanceof SVGSVGElement ? el : el.querySelector('svg');
    if (!target || out.includes(target)) continue;
    if (target.parentElement?.closest('svg')) continue; // drawn with its outer svg
    if (target.closest('button, label, [role="toolbar"], [role="alert"]')) continue; // icons
    const r = target.getBoundingClientRect();
    if (r.width < 24 || r.height < 24) continue; // hidden, or an icon
    out.push(target);
  }
  return out;
}

/**
 * "Figures as laid out": one PNG of the panel's figures where they sit on screen, at device
 * pixels (devicePixelRatio), on the page's background colour. Views are read back from their
 * drawing buffers (a suspended view's picture is used as is); SVGs are drawn from a copy with
 * their computed styles inlined. HTML captions and labels are not drawn.
 */
export async function figuresToPng(root: Element, views: ReadonlyMap<string, GLView>, pad = 12): Promise<SizedPng | null> {
  const els = figureElements(root);
  if (!els.length) return null;
  const rects = els.map((e) => e.getBoundingClientRect());
  const left = Math.min(...rects.map((r) => r.left)) - pad;
  const top = Math.min(...rects.map((r) => r.top)) - pad;
  const right = Math.max(...rects.map((r) => r.right)) + pad;
  const bottom = Math.max(...rects.map((r) => r.bottom)) + pad;
  const dpr = window.devicePixelRatio || 1;
  const canvas = document.createElement('canvas');
  canvas.width = Math.max(1, Math.round((right - left) * dpr));
  canvas.height = Math.max(1, Math.round((bottom - top) * dpr));
  const ctx = canvas.getContext('2d');
  if (!ctx) return null;
  ctx.fillStyle = backgroundOf(root);
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  const byCanvas = new Map([...views.values()].map((v) => [v.canvas as Element, v]));
  let drawn = 0;
  for (let i = 0; i < els.length; i++) {
    const el = els[i]!, r = rects[i]!;
    const x = Math.round((r.left - left) * dpr), y = Math.round((r.top - top) * dpr);
    const w = Math.round(r.width * dpr), h = Math.round(r.height * dpr);
    let source: CanvasImageSource | null = null;
    if (el instanceof HTMLCanvasElement) {
      const view = byCanvas.get(el);
      const px = view?.readPixels(); // null while suspended: its picture is shown instead
      if (px) source = pixelsToCanvas(px);
      else source = el.parentElement?.querySelector<HTMLCanvasElement>(`canvas[data-snapshot]`) ?? null;
    } else if (el instanceof SVGSVGElement) {
      source = await loadImage(`data:image/svg+xml;charset=utf-8,${encodeURIComponent(standaloneSvg(el, w, h))}`);
    }
    if (!source) continue;
    ctx.drawImage(source, x, y, w, h);
    drawn++;
  }
  if (!drawn) return null;
  const blob = await toPng(canvas);
  return blob && { blob, width: canvas.width, height: canvas.height };
}

/**
 * A file name from a panel and its query: "lambert-theta=60.png" without odd characters; with
 * a tag, it goes after the panel ("lambert-1920x1080-theta=60.png").
 */
export function exportName(panel: string, query: string, tag = ''): string {
  const q = query.replace(/[^A-Za-z0-9=.,_-]+/g, '_').slice(0, 80);
  const t = tag.replace(/[^A-Za-z0-9_-]+/g, '_');
  return `${panel}${t ? '-' + t : ''}${q ? '-' + q : ''}.png`;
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

/** "1920x1080" → [1920, 1080]; null for anything else (not WxH, under 16 or over 16384 px). */
export function parseSize(text: string): [number, number] | null {
  const m = /^(\d{2,5})x(\d{2,5})$/.exec(text.trim());
  const w = Number(m?.[1]), h = Number(m?.[2]);
  return w >= 16 && h >= 16 && w <= 16384 && h <= 16384 ? [w, h] : null;
}

/** What a "Save as PNG" button makes (its data-export). */
export type PngKind = 'figures' | 'view' | 'size';

/**
 * Make and offer one of the PNG menu's pictures of panel `id` (mounted as `m`): the figures as
 * laid out, the views as drawn, or the primary view alone at `sizeText` ("1920x1080"; `fallback`
 * where that is not a size). Returns the sentence for the toolbar's status line. It lives here,
 * loaded with the rest of the export on the first click, not in every panel's first download.
 */
export async function savePng(kind: PngKind, m: MountedPanel, id: string, sizeText: string, fallback: readonly [number, number]): Promise<string> {
  if (kind === 'view') {
    const blob = await viewsToPng(m.views.values());
    if (!blob) return 'There is no drawn view to save.';
    const name = exportName(id, m.query());
    download(blob, name);
    return `Saved ${name}.`;
  }
  if (kind === 'figures') {
    const r = await figuresToPng(m.root, m.views);
    if (!r) return 'There are no figures to save.';
    const name = exportName(id, m.query(), `figures-${r.width}x${r.height}`);
    download(r.blob, name);
    return `Saved ${name} (${r.width} × ${r.height}).`;
  }
  const [w, hh] = parseSize(sizeText) ?? fallback;
  const view = primaryView(m.views);
  if (!view) return 'This panel has no WebGL view to render.';
  const r = await viewAtSize(view, w, hh);
  if (!r) return `The ${view.label} cannot be drawn now, so there is nothing to save.`;
  const name = exportName(id, m.query(), `${r.width}x${r.height}`);
  download(r.blob, name);
  if (r.width !== w || r.height !== hh) return `This GPU cannot draw ${w} × ${hh}: saved ${name} at ${r.width} × ${r.height}, the largest it can.`;
  return `Saved ${name} (${r.width} × ${r.height}).`;
}
