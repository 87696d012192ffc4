// The rows of numbers in a point or truth file (`x y` or `i j` per line, blank lines and
// `#` comments skipped), for the scripts that read the dataset's files.
import fs from 'node:fs';

/** @param {string} file */
export function readNumberRows(file) {
  return fs
    .readFileSync(file, 'utf8')
    .split('\n')
    .filter((line) => line.trim() && !line.startsWith('#'))
    .map((line) =>
      line
        .trim()
        .split(/[\s,]+/)
        .map(Number),
    );
}
