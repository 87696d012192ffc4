// The tests at a million points and more: the core's point limit, checked while a file
// is read (4,000,001 points), a case file's limit of 12,000,000 truth edges, and the
// gallery's large example. Seconds each, so kept apart: the mutation run, which would
// rerun them for every mutant of the file readers and the example builders (up to
// minutes each there), leaves this file out.
import { describe, expect, it } from 'vitest';
import { maxTruthEdges, parseCaseJSON } from '../../../web/src/io/caseFiles';
import { findExample } from '../../../web/src/editor/examples';
import { parsePointFile } from '../../../web/src/io/files';
import { pointFileError as errorOf } from '../helpers/pointFileErrors';

describe("the core's point limit, checked while reading", () => {
  it('refuses the 4,000,001st point of a file on its line, before anything is imported', () => {
    const e = errorOf('many.xy', '0 0\n'.repeat(4_000_001));
    expect(e.line).toBe(4_000_001);
    expect(e.message).toBe('many.xy:4000001: more than 4,000,000 points, the most the core takes');
    expect(parsePointFile('enough.xy', '0 0\n'.repeat(4_000_000)).xy.length).toBe(8_000_000);
  }, 60_000);

  it('refuses a case file with more points than the core takes', () => {
    const text = `{"format":"recurve-case","version":1,"points":[${'[0,0],'.repeat(4_000_000)}[0,0]],"truth":[]}`;
    expect(() => parseCaseJSON('big.json', text)).toThrow(
      'big.json: "points" holds 4,000,001 points, more than the 4,000,000 the core takes',
    );
  }, 60_000);
  it('refuses a case file with more truth edges than the core reads', () => {
    const truth = `[${'[0,1],'.repeat(maxTruthEdges)}[0,1]]`;
    const text = `{"format":"recurve-case","version":1,"points":[[0,0],[1,1]],"truth":${truth}}`;
    expect(() => parseCaseJSON('c.json', text)).toThrow(
      `c.json: more than ${maxTruthEdges} truth edges, the limit`,
    );
  }, 60_000);
});

describe('the large example', () => {
  it('is built with a million points', () => {
    const { xy } = findExample('large')!.build();
    expect(xy.length).toBe(2_000_000);
  }, 60_000);
});
