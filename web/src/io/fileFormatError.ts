// The error every import reports: what is wrong, in which file and on which line.

export class FileFormatError extends Error {
  readonly file: string;
  /** 1-based line, or null for whole-file problems. */
  readonly line: number | null;

  constructor(file: string, line: number | null, message: string) {
    super(line === null ? `${file}: ${message}` : `${file}:${line}: ${message}`);
    this.name = 'FileFormatError';
    this.file = file;
    this.line = line;
  }
}
