/**
 * The code editor: CodeMirror 6 with its C/C++ mode (close enough to GLSL for highlighting and
 * brackets). Imported only by this panel, so it loads only on #/shader.
 */
import { cpp } from '@codemirror/lang-cpp';
import { basicSetup, EditorView } from 'codemirror';

export class CodeEditor {
  readonly view: EditorView;
  private silent = false;
  private readonly host: HTMLElement;

  constructor(parent: HTMLElement, label: string, onChange: (text: string) => void) {
    // In a shadow root of its own: CodeMirror's styles then go in as constructed stylesheets,
    // which a strict Content-Security-Policy (style-src 'self') allows; in the page's document
    // they would be <style> elements, which it refuses.
    const host = (this.host = document.createElement('div'));
    host.className = 'task-editor-host';
    parent.append(host);
    const root = host.attachShadow({ mode: 'open' });
    const mount = document.createElement('div');
    mount.className = 'task-editor-mount';
    root.append(mount);
    this.view = new EditorView({
      parent: mount,
      root,
      doc: '',
      extensions: [
        EditorView.theme({ '&': { height: '100%' }, '.cm-scroller': { fontFamily: 'ui-monospace, monospace' } }),
        basicSetup,
        cpp(),
        EditorView.contentAttributes.of({ 'aria-label': label, 'data-editor': 'code' }),
        EditorView.updateListener.of((u) => {
          if (u.docChanged && !this.silent) onChange(u.state.doc.toString());
        }),
      ],
    });
    CodeEditor.labelScroller(this.view, label);
  }

  /** the scroller is a scrollable region: reachable by keyboard, and named (axe: scrollable-region-focusable) */
  private static labelScroller(view: EditorView, label: string): void {
    view.scrollDOM.tabIndex = 0;
    view.scrollDOM.setAttribute('aria-label', `${label} (scroll)`);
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

  /**
   * CodeMirror keeps a Range at module level (its scratch range for measuring text), which holds
   * the last editor's text nodes after destroy(). Taking the editor's host out of the panel cuts
   * the way from there to the panel: without it the closed #/shader (its section, its three
   * canvases and their contexts) stayed in memory until the next editor was made.
   */
  dispose(): void {
    this.view.destroy();
    this.host.remove();
  }
}
