import { describe, expect, it } from 'vitest';
import { embedSnippets } from '../../src/demo/share';
import { DEFAULT_STATE } from '../../src/model/state';

/** Issue 7: the share dialog's snippets are pasted into course pages; nothing in them may break out of an attribute. */
describe('embed snippets escape what they quote', () => {
  const hostile = [
    'https://course.example/a"><script>alert(1)</script>/index.html?x=1#"><img src=x onerror=alert(1)>',
    "https://course.example/it's/<svg onload=alert(1)>/index.html",
    'https://course.example/&quot;&amp;/index.html',
  ];
  for (const page of hostile) {
    it(`from ${page.slice(0, 50)}…`, () => {
      const s = embedSnippets(DEFAULT_STATE, page);
      for (const snippet of [s.elementSnippet, s.iframeSnippet]) {
        // Every attribute value is one double-quoted run without raw < > or ".
        const withoutValues = snippet.replace(/="[^"<>]*"/g, '=""');
        expect(withoutValues).not.toMatch(/[<>]\w*[^<>]*(onerror|onload|<script|<img|<svg)/i);
        expect(withoutValues.match(/</g)!.length).toBe(snippet === s.elementSnippet ? 4 : 2);
        expect(snippet).not.toMatch(/\son\w+=/i);
      }
      // The fragment is dropped; the query is the state's.
      expect(s.pageUrl).not.toContain('#');
      expect(s.pageUrl).toContain('?keys=0:0,2:2,5:-4&');
    });
  }
});
