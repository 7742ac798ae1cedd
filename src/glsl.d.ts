/**
 * `import SOURCES from 'virtual:glsl/programs/a.vert,programs/a.frag'`: those programs and every
 * chunk they #include, by chunk name ("chunks/common.glsl"), for provideChunks()
 * (scripts/glsl-closure.ts builds the record).
 */
declare module 'virtual:glsl/*' {
  const sources: Readonly<Record<string, string>>;
  export default sources;
}
