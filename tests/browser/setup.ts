import { afterEach } from 'vitest';
import { assertNoPageErrors } from './harness.ts';

// Every browser test fails when a page it opened through the harness logged a console error or
// threw an uncaught exception; a test that expects errors says so with page.expectErrors().
afterEach(() => {
  assertNoPageErrors();
});
