/** The `bunny` package (dev dependency, build and test time only): the Stanford bunny as arrays. */
declare module 'bunny' {
  const bunny: { positions: number[][]; cells: number[][] };
  export default bunny;
}
