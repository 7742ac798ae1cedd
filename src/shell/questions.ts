/**
 * A lecture step's question, shown under the lecture bar (on the stage, a box over the top of the
 * side column, so that the primary figure keeps its size): the question, its
 * choices as buttons (keys 1–5), and "Reveal" (Enter, or → on a clicker). The strip does not
 * change the panel itself: lecture mode moves the panel to the answer state when `onReveal` is
 * called, and the explanation appears here.
 */
import { h } from '../ui/dom.ts';
import type { LectureQuestion } from './lecture-states.ts';
import './questions.css';

export class QuestionStrip {
  readonly element = h('section', { class: 'lecture-question', 'data-question': '', 'aria-label': 'Question', hidden: true });
  private readonly text = h('p', { class: 'question-text' });
  private readonly choices = h('div', { class: 'question-choices', role: 'group', 'aria-label': 'Choices' });
  private readonly revealButton = h('button', { type: 'button', 'data-reveal': '', text: 'Reveal (Enter)' });
  // aria-live: the verdict is read out when the answer appears
  private readonly answer = h('p', { class: 'question-answer', 'data-answer': '', 'aria-live': 'polite', hidden: true });
  // after the reveal the box may go, to uncover the controls beneath it on the stage
  private readonly close = h('button', { type: 'button', 'data-question-close': '', hidden: true, text: 'Hide the question' });
  private question: LectureQuestion | null = null;
  private picked = -1;
  /** whether the current question's answer is shown */
  revealed = false;

  constructor(private readonly onReveal: (q: LectureQuestion) => void) {
    this.revealButton.addEventListener('click', () => this.reveal());
    this.close.addEventListener('click', () => {
      this.element.hidden = true;
    });
    this.element.append(h('div', { class: 'question-box' }, this.text, this.choices, this.revealButton, this.answer, this.close));
  }

  /** whether a question is asked and not yet answered */
  get pending(): boolean {
    return !!this.question && !this.revealed;
  }

  /** Ask a question (or none: the strip hides). A new question starts unanswered. */
  show(q: LectureQuestion | undefined): void {
    this.question = q ?? null;
    this.picked = -1;
    this.revealed = false;
    this.element.hidden = !q;
    this.answer.hidden = true;
    this.answer.textContent = '';
    this.close.hidden = true;
    this.revealButton.disabled = false;
    this.choices.replaceChildren();
    if (!q) return;
    this.text.textContent = q.text;
    q.choices.forEach((c, i) => {
      const b = h('button', { type: 'button', 'data-choice': String(i + 1), 'aria-pressed': 'false', text: `${i + 1}. ${c}` });
      b.addEventListener('click', () => this.pick(i));
      this.choices.append(b);
    });
  }

  /** Pick choice i (0-based); ignored after the reveal and out of range. */
  pick(i: number): void {
    if (!this.question || this.revealed || i < 0 || i >= this.question.choices.length) return;
    this.picked = i;
    this.choices.querySelectorAll('[data-choice]').forEach((b, k) => b.setAttribute('aria-pressed', String(k === i)));
  }

  /** Show the answer (once) and ask lecture mode for the answer state. */
  reveal(): void {
    const q = this.question;
    if (!q || this.revealed) return;
    this.revealed = true;
    this.revealButton.disabled = true;
    this.choices.querySelectorAll('[data-choice]').forEach((b, k) => {
      (b as HTMLButtonElement).disabled = true;
      if (k === q.correct) b.setAttribute('data-correct', '');
    });
    const right = `${q.correct + 1}. ${q.choices[q.correct]}`;
    const verdict = this.picked < 0 ? `The answer: ${right}.` : this.picked === q.correct ? `Right: ${right}.` : `Not quite: you picked ${this.picked + 1}; the answer is ${right}.`;
    this.answer.textContent = q.answer ? `${verdict} ${q.answer}` : verdict;
    this.answer.hidden = false;
    this.close.hidden = false;
    this.onReveal(q);
  }
}
