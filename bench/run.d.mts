/** Types of bench/run.mjs for the smoke test. */
export interface BenchRow {
  renderer: string;
  method: string;
  triangles: number;
  width: number;
  height: number;
  ms_median: number;
  ms_iqr: number;
  rmse: number | null;
  maxerr: number | null;
}

export interface InputToFrame {
  width: number;
  height: number;
  changes: number;
  compositing: string;
  goal?: string;
  rows: Array<{ panel: string; control: string | null; changes: number; open_ms: number; median_ms: number | null; p95_ms: number | null }>;
}

export interface BenchResults {
  device: string;
  mode: 'smoke' | 'quick' | 'full';
  rows: BenchRow[];
  ratios: { frame_vs_three: number; first_frame_vs_three: number; js_vs_three: number; frame_vs_floor: number };
  first_frame_ms: { lab: number; 'three.js': number; width: number; height: number; runs: number };
  js_gzip_bytes: { lab_panel: number; lab_bench_page: number; three_minimal_scene: number };
  /** input to frame on the lab's site: a real input event on each panel's first slider to the next frame with data-ready */
  input_to_frame: InputToFrame;
  /** the same with the page composited by SwiftShader too; null when run in the test suite's browser */
  input_to_frame_swiftshader_compositing: InputToFrame | null;
  [k: string]: unknown;
}

export interface BenchOptions {
  quick?: boolean;
  smoke?: boolean;
  out?: string;
  browserWSEndpoint?: string;
  log?: (line: string) => void;
}

export function runBench(o?: BenchOptions): Promise<BenchResults>;
export function table(r: BenchResults): string;
export function parseArgs(argv: string[]): Required<Pick<BenchOptions, 'quick' | 'smoke' | 'out'>>;

/** Run Vite builds as `npm run build` makes them (NODE_ENV=production), restoring NODE_ENV after. */
export function asShipped<T>(build: () => Promise<T>): Promise<T>;
