export * from './schema.ts';
export * from './url.ts';
