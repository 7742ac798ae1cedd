export * from './preprocess.ts';
export * from './assemble.ts';
export * from './features.ts';
