/**
 * The code editor: CodeMirror 6 with its C/C++ mode (close enough to GLSL for highlighting and
 * brackets). Imported only by this panel, so it loads only on #/shader.
 */
import { cpp } from '@codemirror/lang-cpp';
import { basicSetup, EditorView } from 'codemirror';

export class CodeEditor {
  readonly view: EditorView;
  private silent = false;

  constructor(parent: HTMLElement, label: string, onChange: (text: string) => void) {
    this.view = new EditorView({
      parent,
      doc: '',
      extensions: [
        basicSetup,
        cpp(),
        EditorView.contentAttributes.of({ 'aria-label': label, 'data-editor': 'code' }),
        EditorView.updateListener.of((u) => {
          if (u.docChanged && !this.silent) onChange(u.state.doc.toString());
        }),
      ],
    });
  }

  get value(): string {
    return this.view.state.doc.toString();
  }

  /** Replace the text without reporting it as the student's edit (the address changed). */
  set(text: string): void {
    if (text === this.value) return;
    this.silent = true;
    this.view.dispatch({ changes: { from: 0, to: this.view.state.doc.length, insert: text } });
    this.silent = false;
  }

  dispose(): void {
    this.view.destroy();
  }
}
