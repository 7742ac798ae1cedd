import { countDraw, track } from '../../gl/stats.ts';
import { EDGE_BOUNDARY, EDGE_CREASE, EDGE_SILHOUETTE, type EdgeAdjacency } from '../../mesh/edges.ts';

/** Which kinds to draw; an edge that is two kinds at once is drawn as the first that is on. */
export interface EdgeSelection {
  silhouette: boolean;
  crease: boolean;
  boundary: boolean;
}

/**
 * The selected edges as screen-space quads (programs/edges.vert): six vertices per edge (two
 * triangles), each with both ends, its corner and its kind. Rebuilt whenever the flags change
 * (the view turned, the crease angle moved): one buffer, re-filled.
 */
export class EdgeQuads {
  private vao: WebGLVertexArrayObject | null;
  private buffer: WebGLBuffer | null;
  count = 0;

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.vao = gl.createVertexArray();
    track('vertexArray', 1);
    this.buffer = gl.createBuffer();
    track('buffer', 1);
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    const stride = 9 * 4;
    const attr = (loc: number, size: number, offset: number): void => {
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, size, gl.FLOAT, false, stride, offset * 4);
    };
    attr(0, 3, 0); // a_from
    attr(1, 3, 3); // a_to
    attr(2, 2, 6); // a_corner
    attr(3, 1, 8); // a_kind
    gl.bindVertexArray(null);
  }

  update(adj: EdgeAdjacency, positions: Float64Array, flags: Uint8Array, show: EdgeSelection): void {
    const kinds: number[] = [];
    const chosen: number[] = [];
    for (let k = 0; k < flags.length; k++) {
      const f = flags[k]!;
      const kind = show.silhouette && f & EDGE_SILHOUETTE ? 0 : show.crease && f & EDGE_CREASE ? 1 : show.boundary && f & EDGE_BOUNDARY ? 2 : -1;
      if (kind < 0) continue;
      chosen.push(k);
      kinds.push(kind);
    }
    const data = new Float32Array(chosen.length * 6 * 9);
    const corners = [[0, -1], [1, -1], [1, 1], [0, -1], [1, 1], [0, 1]] as const;
    let o = 0;
    chosen.forEach((k, j) => {
      const a = adj.a[k]!, b = adj.b[k]!;
      for (const [along, side] of corners) {
        data[o++] = positions[3 * a]!;
        data[o++] = positions[3 * a + 1]!;
        data[o++] = positions[3 * a + 2]!;
        data[o++] = positions[3 * b]!;
        data[o++] = positions[3 * b + 1]!;
        data[o++] = positions[3 * b + 2]!;
        data[o++] = along;
        data[o++] = side;
        data[o++] = kinds[j]!;
      }
    });
    const gl = this.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    gl.bufferData(gl.ARRAY_BUFFER, data, gl.DYNAMIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.count = chosen.length * 6;
  }

  draw(): void {
    if (!this.vao || this.count === 0) return;
    const gl = this.gl;
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLES, 0, this.count);
    countDraw();
    gl.bindVertexArray(null);
  }

  dispose(): void {
    if (this.vao) {
      this.gl.deleteVertexArray(this.vao);
      track('vertexArray', -1);
      this.vao = null;
    }
    if (this.buffer) {
      this.gl.deleteBuffer(this.buffer);
      track('buffer', -1);
      this.buffer = null;
    }
  }
}
