// The embeddable viewer's addresses: `?embed=1` (view only) or `?embed=edit` before any
// share-link hash, the full editor's address for the same state, and the <iframe> snippet
// the Share dialog offers.

export type EmbedMode = 'view' | 'edit';

/** The embed mode a page address asks for, or null for the full editor. */
export function embedModeOf(search: string): EmbedMode | null {
  const value = new URLSearchParams(search).get('embed');
  if (value === null) return null;
  return value === 'edit' ? 'edit' : value === '0' || value === 'false' ? null : 'view';
}

/** `href` with the embed parameter set to `mode` (or removed for null); hash kept. */
export function withEmbedMode(href: string, mode: EmbedMode | null): string {
  const url = new URL(href);
  if (mode === null) url.searchParams.delete('embed');
  else url.searchParams.set('embed', mode === 'edit' ? 'edit' : '1');
  return url.href;
}

const attribute = (text: string) =>
  text.replaceAll('&', '&amp;').replaceAll('"', '&quot;').replaceAll('<', '&lt;');

/** Default size of the embed: room for a drawing and the bar, at a 16:10 ratio. */
export const embedSize = { width: 640, height: 400 };

/** An <iframe> showing the state at `href` (a share link), titled for screen readers. */
export function embedSnippet(href: string, title: string): string {
  const src = withEmbedMode(href, 'view');
  return (
    `<iframe src="${attribute(src)}" width="${embedSize.width}" height="${embedSize.height}" ` +
    `title="${attribute(title)}" style="border: 1px solid #d9dde5; border-radius: 8px" ` +
    `loading="lazy" allow="clipboard-write"></iframe>`
  );
}
