import type { Schema } from '../../params/schema.ts';
import { MAX_CODE } from './guard.ts';
import { TASK_IDS } from './tasks.ts';

export const schema = [
  { name: 'task', label: 'Task', type: 'enum', options: TASK_IDS, default: 'lambert', help: 'which shade() to write' },
  { name: 'code', label: 'Your code (the body of shade)', type: 'text', maxLength: MAX_CODE, default: '', help: 'GLSL ES 3.00, percent-encoded; empty: the task’s starting code', when: () => false },
] as const satisfies Schema;
