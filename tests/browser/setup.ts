import { afterAll, afterEach } from 'vitest';
import { assertNoPageErrors, closeLeftoverPages } from './harness.ts';

// Every browser test fails when a page it opened through the harness logged a console error or
// threw an uncaught exception; a test that expects errors says so with page.expectErrors().
afterEach(() => {
  assertNoPageErrors();
});

// A page a file leaves open is closed here, and said (see closeLeftoverPages).
afterAll(async () => {
  const left = await closeLeftoverPages();
  if (left.length) console.warn(`LEFT OPEN by this file: ${left.join(', ')}`);
});
