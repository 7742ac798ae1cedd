/**
 * KaTeX and its stylesheet, in a chunk of their own: src/panels/equation.ts imports this module
 * when a panel with a live equation opens, so the panel's first frame does not wait for KaTeX's
 * download (about 260 kB of script and 25 kB of CSS before compression).
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';

export const render: (tex: string, element: HTMLElement, options: katex.KatexOptions) => void = katex.render;
