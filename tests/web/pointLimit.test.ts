// The core's point limit, checked while a file is read: 4,000,001 points, so seconds per
// test. Kept apart from files.test.ts so that the mutation run, which would rerun them
// for every mutant of the readers (minutes each there), can leave them out.
import { describe, expect, it } from 'vitest';
import { parseCaseJSON } from '../../web/src/io/caseFiles';
import { FileFormatError, parsePointFile } from '../../web/src/io/files';

function errorOf(name: string, text: string): FileFormatError {
  try {
    parsePointFile(name, text);
  } catch (error) {
    expect(error).toBeInstanceOf(FileFormatError);
    return error as FileFormatError;
  }
  throw new Error('expected an error');
}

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
});
