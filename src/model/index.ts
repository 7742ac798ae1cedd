export * from './vec.ts';
export * from './lambert.ts';
export * from './phong.ts';
export * from './reflect.ts';
export * from './lights.ts';
export * from './lighting.ts';
export * from './encode.ts';
