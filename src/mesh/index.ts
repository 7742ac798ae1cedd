export * from './mesh.ts';
export * from './shapes.ts';
export * from './normals.ts';
