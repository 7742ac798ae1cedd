import { provideChunks } from '../../gl/sources.ts';
import type { MeshData } from '../../mesh/mesh.ts';
import { flatMesh, withCreaseNormals } from '../../mesh/normals.ts';
import { cube } from '../../mesh/shapes.ts';
import type { PanelHost, PanelInstance, PanelModule } from '../../shell/panel.ts';
import { h } from '../../ui/dom.ts';
import { formatNumber } from '../../ui/format.ts';
import { readoutList } from '../../ui/readout.ts';
import { loadModel } from '../model-files.ts';
import { SURFACE_SHADERS } from '../surface-shaders.ts';
import { TriangleDiagram } from './diagram.ts';
import { computed, listing, listingCamera, modelCamera, normalsOfListing, stateOf, type NormalsState, type NormalsValues } from './model.ts';
import { MeshView } from './scene.ts';
import { schema } from './schema.ts';
import { summary } from './summary.ts';

const num = (x: number): string => (Number.isInteger(x) ? String(x) : formatNumber(x, 3));
const vec = (v: readonly number[]): string => v.map(num).join(',');

function mount(host: PanelHost<NormalsValues>): PanelInstance<NormalsValues> {
  provideChunks(SURFACE_SHADERS);

  const diagram = new TriangleDiagram((name, p) => host.set({ [name]: p }), () => stateOf(host.values()));
  host.figure(diagram.element, { primary: true });

  // OpenGL's state machine: the listing, what each vertex gets, and the shaded result
  const listingView = host.view('listing', 'The triangle as OpenGL shades it from the listing (Gouraud, back faces culled)');
  const listingScene = new MeshView();
  listingScene.projection = 'orthographic';
  listingView.setScene(listingScene);
  const code = h('pre', { class: 'gl-listing', 'aria-label': 'The OpenGL listing' });
  const gets = h('table', { class: 'lecture-table' });
  const listingCaption = h('figcaption');
  host.figure(h('figure', { class: 'plot-figure' }, h('h2', { text: 'OpenGL uses the last normal specified (slide 111)' }), code, h('div', { class: 'table-scroll', tabindex: 0, role: 'region', 'aria-label': 'What each vertex gets' }, gets), listingCaption));

  // facet against averaged on a real model (slides 107–109)
  const facetView = host.view('facet', 'Facet normals: one per triangle');
  const averagedView = host.view('averaged', 'Averaged vertex normals');
  const facetScene = new MeshView(), averagedScene = new MeshView();
  facetView.setScene(facetScene);
  averagedView.setScene(averagedScene);
  facetView.element.append(h('figcaption', { text: 'Facet normals: the cross product of each triangle, lit per pixel — every triangle flat.' }));
  const avgCaption = h('figcaption');
  averagedView.element.append(avgCaption);

  const nx = host.readout('nx', 'unit normal x', (x) => formatNumber(x, 4));
  const ny = host.readout('ny', 'unit normal y', (x) => formatNumber(x, 4));
  const nz = host.readout('nz', 'unit normal z', (x) => formatNumber(x, 4));
  const area = host.readout('area', 'area = |u × v| / 2', (x) => formatNumber(x, 5));
  const facingR = host.readout('facing', 'which side faces the eye: 1 front, −1 back, 0 edge-on', (x) => (x > 0 ? 'front (drawn)' : x < 0 ? 'back (culled)' : 'edge-on'));
  const crossText = h('p', { class: 'note' });
  host.side.append(h('p', { class: 'note', text: 'u = (2nd point − 1st), v = (3rd − 1st) in the order sent; n = u × v / |u × v|. Counter-clockwise order seen from the eye (on +z) makes n face it (slide 110).' }));
  host.side.append(readoutList([['n_x', nx], ['n_y', ny], ['n_z', nz], ['area', area], ['facing', facingR]]), crossText);

  const models = new Map<string, MeshData>();
  const modelOf = async (name: NormalsState['model']): Promise<MeshData> => {
    let m = models.get(name);
    if (!m) {
      m = name === 'cube' ? cube() : await loadModel(name);
      models.set(name, m);
    }
    return m;
  };
  let averagedKey = '';
  let averaged: MeshData | null = null;
  let facet: { name: string; mesh: MeshData } | null = null;

  return {
    async update(values) {
      const s = stateOf(values);
      const c = computed(s);
      diagram.update(s, c);
      nx.set(c.unit[0]);
      ny.set(c.unit[1]);
      nz.set(c.unit[2]);
      area.set(c.area);
      facingR.set(c.facing === 'front' ? 1 : c.facing === 'back' ? -1 : 0);
      crossText.textContent = `u = (${vec(c.u)}), v = (${vec(c.v)}); u × v = (${vec(c.cross)}), |u × v| = ${formatNumber(2 * c.area, 5)}.`;

      // the listing and the normal each vertex gets
      const calls = listing(s);
      const got = normalsOfListing(calls);
      code.textContent = ['glBegin(GL_TRIANGLES);', ...calls.map((k) => `  ${k.fn}(${vec(k.args)});`), 'glEnd();'].join('\n');
      gets.replaceChildren(h('tr', {}, h('th', { text: 'vertex' }), h('th', { text: 'gets the normal' }), h('th', { text: 'from' })));
      got.forEach((g, i) => gets.append(h('tr', { 'data-vertex': i, 'data-normal': vec(g.normal) }, h('td', { text: `(${vec(g.vertex)})` }), h('td', { text: `(${vec(g.normal)})` }), h('td', { text: g.from < 0 ? 'initial state (0,0,1)' : `line ${g.from + 2}` }))));
      listingCaption.textContent = s.spec === 'none' ? 'No glNormal3f: every vertex gets OpenGL’s initial normal (0, 0, 1) — “assumes all identical”, so the triangle is one flat shade whatever its orientation.' : s.spec === 'face' ? 'One glNormal3f before the first vertex: all three take it, one flat shade (per-face normals).' : 'A glNormal3f before each vertex: each takes its own, and the colour is interpolated across the triangle (per-vertex normals).';
      const W = listingView.canvas.width || 360, H = listingView.canvas.height || 360;
      const cam = listingCamera(s, W, H);
      const positions = new Float64Array(got.flatMap((g) => [...g.vertex]));
      const normals = new Float64Array(got.flatMap((g) => [...g.normal]));
      listingScene.s = { mesh: { positions, normals, indices: Uint32Array.from([0, 1, 2]) }, key: `${positions.join()}|${normals.join()}`, modelView: cam.modelView, projection: cam.projection, normalMatrix: [1, 0, 0, 0, 1, 0, 0, 0, 1], shading: 'gouraud', gamma: s.gamma };
      listingView.drawUnlessShown();

      // the model, facet and averaged
      let m: MeshData;
      try {
        m = await modelOf(s.model);
        host.notify(null, 'normals-model');
      } catch (err) {
        host.notify(`${(err as Error).message}. Showing the cube instead.`, 'normals-model');
        m = await modelOf('cube');
      }
      const name = models.get(s.model) === m ? s.model : 'cube';
      if (!facet || facet.name !== name) facet = { name, mesh: flatMesh(m) };
      const ak = `${name}|${s.crease}`;
      if (ak !== averagedKey) {
        averaged = withCreaseNormals(m, 'uniform', s.crease);
        averagedKey = ak;
      }
      const MW = facetView.canvas.width || 360, MH = facetView.canvas.height || 360;
      const mc = modelCamera(s.turn, MW, MH);
      facetScene.s = { mesh: facet.mesh, key: name, ...mc, shading: 'phong', gamma: s.gamma };
      averagedScene.s = { mesh: averaged!, key: ak, ...mc, shading: 'phong', gamma: s.gamma };
      // each view drawn only when what it shows changed: a crease move redraws one teapot, a vertex drag neither
      facetView.drawUnlessShown();
      averagedView.drawUnlessShown();
      avgCaption.textContent = `Averaged: each vertex takes the facet normals around it, averaged (slide 88)${s.crease < 180 ? `, except across edges sharper than ${num(s.crease)}°, which keep a hard edge` : ''}; lit per pixel. The silhouette stays polygonal.`;
    },
    dispose() {
      // the views (and their scenes) are disposed by the host
    },
  };
}

const panel: PanelModule<typeof schema> = { schema, summary, key: ['winding', 'spec', 'p0', 'crease'], mount };
export default panel;
