/**
 * Where the built site's own files (public/: models, icons) are: beside index.html on the lab's
 * page, beside shading-lab.js for a <shading-lab> element on a course page (whose document may
 * sit in another folder). The element's script says so when it loads.
 */
let root: string | null = null;

export function siteRoot(): string {
  return root ?? document.baseURI;
}

/** Called by the element's script with the folder it was loaded from. */
export function setSiteRoot(url: string): void {
  root = url;
}
