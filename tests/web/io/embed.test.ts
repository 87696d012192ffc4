// The embed's addresses: which mode a page address asks for, the editor's address for the
// same state, and the <iframe> snippet (escaped, sized, titled).
import { describe, expect, it } from 'vitest';
import { embedModeOf, embedSnippet, withEmbedMode } from '../../../web/src/io/embed';

describe('embed addresses', () => {
  it('read the mode from the query', () => {
    expect(embedModeOf('')).toBeNull();
    expect(embedModeOf('?renderer=2d')).toBeNull();
    expect(embedModeOf('?embed=1')).toBe('view');
    expect(embedModeOf('?embed')).toBe('view');
    expect(embedModeOf('?renderer=2d&embed=edit')).toBe('edit');
    expect(embedModeOf('?embed=0')).toBeNull();
  });

  it('switch between embed and editor keeping the other parameters and the hash', () => {
    const embed = 'https://example.org/app/?renderer=2d&embed=1#v=1&pts=abc&alg=crust';
    expect(withEmbedMode(embed, null)).toBe(
      'https://example.org/app/?renderer=2d#v=1&pts=abc&alg=crust',
    );
    expect(withEmbedMode('https://example.org/#ex=spiral', 'edit')).toBe(
      'https://example.org/?embed=edit#ex=spiral',
    );
  });

  it('give an iframe with the embed address, a size and an escaped title', () => {
    const snippet = embedSnippet('https://example.org/#ex=spiral&alg=auto', 'Curves "A" & <B>');
    expect(snippet).toMatch(
      /^<iframe src="https:\/\/example\.org\/\?embed=1#ex=spiral&amp;alg=auto" width="640" height="400" /,
    );
    expect(snippet).toContain('title="Curves &quot;A&quot; &amp; &lt;B>"');
    expect(snippet).toMatch(/><\/iframe>$/);
    // The escaped src reads back as the embed address.
    const src = snippet.match(/src="([^"]*)"/)![1].replaceAll('&amp;', '&');
    expect(embedModeOf(new URL(src).search)).toBe('view');
    expect(new URL(src).hash).toBe('#ex=spiral&alg=auto');
  });
});
