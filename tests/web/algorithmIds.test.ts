// An algorithm's facts live in its descriptor in the core's registry: the app (web/src)
// and the CLI (cpp/cli) read them from there and never name an algorithm in their code.
// This scans their string literals (and, in TypeScript, object keys and case labels) for
// the registry's ids, as the generated algorithm list gives them. Comments may name one.
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { builtAlgorithms } from '../../web/src/core/builtAlgorithms';

const root = fileURLToPath(new URL('../..', import.meta.url));
const ids = new Set(builtAlgorithms.map((a) => a.id));

function filesUnder(dir: string, pattern: RegExp): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) return entry.name === 'generated' ? [] : filesUnder(full, pattern);
    return pattern.test(entry.name) ? [full] : [];
  });
}

/** The ids a piece of text names, as whole tokens (an id may hold '-': "nn-crust" is not
 * "crust"). */
function idsIn(text: string): string[] {
  return text.split(/[^\w-]+/).filter((token) => ids.has(token));
}

/** `file:line: id` for each id in a TypeScript file's strings, templates and keys. */
function inTypeScript(file: string, text = readFileSync(file, 'utf8')): string[] {
  const source = ts.createSourceFile(file, text, ts.ScriptTarget.Latest);
  const found: string[] = [];
  const report = (node: ts.Node, text: string) => {
    const line = source.getLineAndCharacterOfPosition(node.getStart(source)).line + 1;
    for (const id of idsIn(text)) found.push(`${path.relative(root, file)}:${line}: ${id}`);
  };
  const visit = (node: ts.Node): void => {
    if (ts.isStringLiteralLike(node) || ts.isTemplateLiteralToken(node)) report(node, node.text);
    else if (
      (ts.isPropertyAssignment(node) || ts.isPropertySignature(node)) &&
      ts.isIdentifier(node.name)
    )
      report(node.name, node.name.text);
    ts.forEachChild(node, visit);
  };
  visit(source);
  return found;
}

/** `file:line: id` for each id in a C++ file's string literals (comments left out). */
function inCpp(file: string, text = readFileSync(file, 'utf8')): string[] {
  const found: string[] = [];
  // Comments, then string and character literals, in the order they start.
  const tokens = /\/\/[^\n]*|\/\*[\s\S]*?\*\/|"(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*'/g;
  for (const m of text.matchAll(tokens)) {
    if (!m[0].startsWith('"')) continue;
    const line = text.slice(0, m.index).split('\n').length;
    for (const id of idsIn(m[0].slice(1, -1)))
      found.push(`${path.relative(root, file)}:${line}: ${id}`);
  }
  return found;
}

describe('algorithm ids outside the registry', () => {
  it('are found where they are named: in the descriptors, keys, strings and templates', () => {
    expect(ids.size).toBeGreaterThan(3);
    const descriptors = filesUnder(path.join(root, 'cpp/src/algorithms'), /\.cpp$/);
    expect(new Set(descriptors.flatMap((f) => inCpp(f)).map((hit) => hit.split(': ')[1]))).toEqual(
      ids,
    );
    const [first, second, third] = builtAlgorithms.map((a) => a.id);
    const app = [
      `const growth = { ${first}: 2 };`,
      `if (id === '${second}') run(\`\${n} with ${third}\`);`,
      `// ${first} in a comment; 'x${first}' and '${first}x' are other words`,
    ].join('\n');
    expect(inTypeScript(path.join(root, 'web/src/x.ts'), app)).toEqual([
      `web/src/x.ts:1: ${first}`,
      `web/src/x.ts:2: ${second}`,
      `web/src/x.ts:2: ${third}`,
    ]);
    const cli = `// ${first}\n/* "${second}" */ auto x = "use ${third}, 'a'";\nchar c = '"';`;
    expect(inCpp(path.join(root, 'cpp/cli/x.cpp'), cli)).toEqual([`cpp/cli/x.cpp:2: ${third}`]);
  });

  it('appear nowhere in the app’s code (web/src, but its generated list)', () => {
    const files = filesUnder(path.join(root, 'web/src'), /\.(ts|js|mjs)$/);
    expect(files.length).toBeGreaterThan(50);
    // WebGL's and GLSL's alpha is the colour channel, not the alpha-shape algorithm.
    const colourChannel = /^web\/src\/render\/gl\w+\.ts:\d+: alpha$/;
    const found = files.flatMap((f) => inTypeScript(f)).filter((hit) => !colourChannel.test(hit));
    expect(found).toEqual([]);
  });

  it('appear nowhere in the CLI’s code (cpp/cli)', () => {
    const files = filesUnder(path.join(root, 'cpp/cli'), /\.(cpp|hpp)$/);
    expect(files.length).toBeGreaterThan(5);
    expect(files.flatMap((f) => inCpp(f))).toEqual([]);
  });
});
