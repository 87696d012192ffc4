// The one drawing module of the docs' pictures. A figure is a row of panels: the CLI's own
// drawing (`recurve reconstruct --format svg`, nested as it is) or one of its stages
// (`--stages --format json`), which the CLI does not draw. Charts plot recorded benchmark
// data. Every number is written rounded to a fixed precision, so the same data give the
// same bytes.

const font = 'font-family="sans-serif"';
const ink = '#263238';
const faint = '#78909c';
/** One colour per algorithm, in the registry's order (a variant shares its base's). */
const palette = [
  '#1f77b4',
  '#ff7f0e',
  '#2ca02c',
  '#d62728',
  '#9467bd',
  '#8c564b',
  '#e377c2',
  '#7f7f7f',
  '#bcbd22',
  '#17becf',
];

/** A coordinate rounded to a tenth ("-0" written as "0"). */
const num = (v) => {
  const r = Math.round(v * 10) / 10;
  return String(r === 0 ? 0 : r);
};

export const escapeXml = (text) =>
  String(text)
    .replaceAll('&', '&amp;')
    .replaceAll('<', '&lt;')
    .replaceAll('>', '&gt;')
    .replaceAll('"', '&quot;');

/** Splits `text` into lines of at most `width` characters, at spaces. */
function wrap(text, width) {
  const lines = [];
  let line = '';
  for (const word of text.split(' ')) {
    if (line && line.length + 1 + word.length > width) {
      lines.push(line);
      line = word;
    } else line = line ? `${line} ${word}` : word;
  }
  if (line) lines.push(line);
  return lines;
}

/** Lines of text centred on x, from baseline y down. */
function textLines(lines, x, y, attributes) {
  return lines
    .map(
      (line, i) =>
        `<text x="${num(x)}" y="${num(y + 16 * i)}" text-anchor="middle" ${font} ${attributes}>${escapeXml(line)}</text>`,
    )
    .join('\n');
}

const root = (width, height, title, description) =>
  [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${num(width)}" height="${num(height)}" viewBox="0 0 ${num(width)} ${num(height)}" role="img">`,
    `<title>${escapeXml(title)}</title>`,
    description ? `<desc>${escapeXml(description)}</desc>` : '',
    `<rect width="100%" height="100%" fill="#fff"/>`,
  ].filter(Boolean);

/** The CLI's SVG as a nested svg element in a box, its own drawing untouched. Its strokes
 * keep their width on screen; its point discs are scaled to `pointRadius` pixels. */
function cliPanel(svg, box, id) {
  const open = svg.match(/<svg\b[^>]*>/);
  const viewBox = open?.[0].match(/viewBox="([^"]+)"/)?.[1];
  if (!open || !viewBox) throw new Error('docs: the CLI wrote an SVG without a viewBox');
  const inner = svg.slice(open.index + open[0].length, svg.lastIndexOf('</svg>')).trim();
  const [, , w, h] = viewBox.split(/[\s,]+/).map(Number);
  const scale = Math.min(box.width / w, box.height / h);
  return [
    `<style>#${id} circle { r: ${num(2.2 / scale)}px } #${id} :is(line, polyline, polygon, path) { vector-effect: non-scaling-stroke }</style>`,
    `<svg id="${id}" class="cli" x="${num(box.x)}" y="${num(box.y)}" width="${num(box.width)}" height="${num(box.height)}" viewBox="${viewBox}" preserveAspectRatio="xMidYMid meet">`,
    inner,
    '</svg>',
  ].join('\n');
}

const edgeKey = ([a, b]) => (a < b ? `${a} ${b}` : `${b} ${a}`);

/** A stage: its edges (those not in `previous` in red, those of `previous` it dropped
 * dashed), its circles, its marked points (ringed) and the samples, fitted into the box
 * with y up. */
function stagePanel(points, stage, previous, box, id) {
  const xs = points.map((p) => p[0]),
    ys = points.map((p) => p[1]);
  const minX = Math.min(...xs),
    maxX = Math.max(...xs),
    minY = Math.min(...ys),
    maxY = Math.max(...ys);
  const pad = 10;
  const scale = Math.min(
    (box.width - 2 * pad) / (maxX - minX || 1),
    (box.height - 2 * pad) / (maxY - minY || 1),
  );
  const left = box.x + (box.width - (maxX - minX) * scale) / 2;
  const top = box.y + (box.height - (maxY - minY) * scale) / 2;
  const at = ([x, y]) => [left + (x - minX) * scale, top + (maxY - y) * scale];
  const line = (e, attributes) => {
    const [x1, y1] = at(points[e[0]]),
      [x2, y2] = at(points[e[1]]);
    return `<line x1="${num(x1)}" y1="${num(y1)}" x2="${num(x2)}" y2="${num(y2)}" ${attributes}/>`;
  };
  const kept = new Set(stage.edges.map(edgeKey));
  const before = previous ? new Set(previous.edges.map(edgeKey)) : kept;
  // Circles (spheres of influence, clusters) may reach past the samples: clipped.
  const parts = [
    `<clipPath id="${id}"><rect x="${num(box.x)}" y="${num(box.y)}" width="${num(box.width)}" height="${num(box.height)}"/></clipPath>`,
    `<g clip-path="url(#${id})">`,
  ];
  for (const [x, y, r] of stage.circles ?? []) {
    const [cx, cy] = at([x, y]);
    parts.push(
      `<circle cx="${num(cx)}" cy="${num(cy)}" r="${num(r * scale)}" fill="#eceff1" stroke="#b0bec5"/>`,
    );
  }
  for (const e of previous?.edges ?? [])
    if (!kept.has(edgeKey(e)))
      parts.push(line(e, 'stroke="#90a4ae" stroke-width="1.5" stroke-dasharray="4 3"'));
  for (const e of stage.edges)
    parts.push(
      before.has(edgeKey(e))
        ? line(e, `stroke="${ink}" stroke-width="1.5"`)
        : line(e, 'stroke="#c62828" stroke-width="2.5"'),
    );
  for (const p of stage.points ?? []) {
    const [x, y] = at(p);
    parts.push(
      `<circle cx="${num(x)}" cy="${num(y)}" r="5" fill="none" stroke="#ef6c00" stroke-width="1.5"/>`,
    );
  }
  for (const p of points) {
    const [x, y] = at(p);
    parts.push(`<circle cx="${num(x)}" cy="${num(y)}" r="2.2" fill="#1565c0"/>`);
  }
  parts.push('</g>');
  return parts.join('\n');
}

/**
 * A row of panels with a caption under each, and the title and where the points come
 * from under all.
 * @param {{ title: string, source: string, description?: string, points: number[][],
 *   panels: { caption: string, svg?: string, stage?: any, previous?: any }[] }} figure
 *   a panel is the CLI's `svg`, or a `stage` of its JSON drawn against `previous`
 */
export function figure({ title, source, description, points, panels }) {
  const width = 340;
  const xs = points.map((p) => p[0]),
    ys = points.map((p) => p[1]);
  const aspect = (Math.max(...ys) - Math.min(...ys)) / (Math.max(...xs) - Math.min(...xs) || 1);
  const height = Math.round(Math.min(340, Math.max(150, width * aspect)));
  const captions = panels.map((p) => wrap(p.caption, 44));
  const captionLines = Math.max(...captions.map((c) => c.length));
  const titleLines = [...wrap(title, 44 * panels.length), ...wrap(source, 50 * panels.length)];
  const total = height + 14 + 16 * captionLines + 8 + 16 * titleLines.length;
  const out = root(width * panels.length, total, title, description);
  panels.forEach((panel, i) => {
    const box = { x: i * width + 4, y: 4, width: width - 8, height: height - 8 };
    out.push(
      `<rect x="${num(box.x)}" y="${num(box.y)}" width="${num(box.width)}" height="${num(box.height)}" fill="none" stroke="#cfd8dc"/>`,
    );
    if (panel.svg) out.push(cliPanel(panel.svg, box, `panel${i}`));
    else out.push(stagePanel(points, panel.stage, panel.previous, box, `panel${i}`));
    out.push(
      textLines(captions[i], i * width + width / 2, height + 14, `font-size="13" fill="${ink}"`),
    );
  });
  out.push(
    textLines(
      titleLines,
      (width * panels.length) / 2,
      height + 14 + 16 * captionLines + 8,
      `font-size="12" fill="${faint}"`,
    ),
    '</svg>',
    '',
  );
  return out.join('\n');
}

/** Colours by algorithm name: a parameter variant ("cncur (delta=1.8)") takes its base's
 * colour, lighter. */
function colours(names) {
  const bases = [...new Set(names.map((n) => n.split(' (')[0]))];
  return names.map((n) => ({
    colour: palette[bases.indexOf(n.split(' (')[0]) % palette.length],
    variant: n.includes(' ('),
  }));
}

/** A legend of swatches in rows across `width`, from y; returns its parts and height. */
function legend(entries, x0, y0, width) {
  const parts = [];
  const cell = 170;
  const perRow = Math.max(1, Math.floor(width / cell));
  entries.forEach(({ name, swatch }, i) => {
    const x = x0 + (i % perRow) * cell,
      y = y0 + Math.floor(i / perRow) * 18;
    parts.push(
      swatch(x, y),
      `<text x="${num(x + 26)}" y="${num(y + 4)}" ${font} font-size="12" fill="${ink}">${escapeXml(name)}</text>`,
    );
  });
  return { parts, height: Math.ceil(entries.length / perRow) * 18 };
}

/**
 * Grouped bars of percentages: one group per label, one bar per series.
 * @param {{ title: string, yLabel: string, groups: string[],
 *   series: { name: string, values: (number | null)[] }[] }} chart
 */
export function barChart({ title, yLabel, groups, series }) {
  const bar = 6,
    gap = 14,
    left = 48,
    plotHeight = 220;
  const groupWidth = series.length * bar + gap;
  const width = left + groups.length * groupWidth + 24;
  const styles = colours(series.map((s) => s.name));
  const key = legend(
    series.map((s, i) => ({
      name: s.name,
      swatch: (x, y) =>
        `<rect x="${num(x)}" y="${num(y - 6)}" width="20" height="10" fill="${styles[i].colour}"${styles[i].variant ? ' fill-opacity="0.45"' : ''}/>`,
    })),
    left,
    40,
    width - left,
  );
  const top = 40 + key.height + 12;
  const bottom = top + plotHeight;
  const y = (v) => bottom - (v / 100) * plotHeight;
  const parts = [
    `<text x="${num(width / 2)}" y="22" text-anchor="middle" ${font} font-size="15" fill="${ink}">${escapeXml(title)}</text>`,
    ...key.parts,
  ];
  for (const tick of [0, 25, 50, 75, 100]) {
    parts.push(
      `<line x1="${left}" y1="${num(y(tick))}" x2="${num(width - 10)}" y2="${num(y(tick))}" stroke="#eceff1"/>`,
      `<text x="${left - 6}" y="${num(y(tick) + 4)}" text-anchor="end" ${font} font-size="11" fill="${faint}">${tick}</text>`,
    );
  }
  parts.push(
    `<text transform="translate(14 ${num((top + bottom) / 2)}) rotate(-90)" text-anchor="middle" ${font} font-size="12" fill="${ink}">${escapeXml(yLabel)}</text>`,
  );
  groups.forEach((label, g) => {
    const x0 = left + g * groupWidth + gap / 2;
    series.forEach((s, i) => {
      const v = s.values[g];
      if (v === null || v === undefined) return;
      // A zero still shows, as a hairline, so "0%" is told apart from "not run".
      const h = Math.max((v / 100) * plotHeight, 1);
      parts.push(
        `<rect x="${num(x0 + i * bar)}" y="${num(bottom - h)}" width="${bar - 1}" height="${num(h)}" fill="${styles[i].colour}"${styles[i].variant ? ' fill-opacity="0.45"' : ''}><title>${escapeXml(`${s.name}, ${label}: ${v.toFixed(1)}%`)}</title></rect>`,
      );
    });
    parts.push(
      textLines(
        wrap(label, 12),
        x0 + (series.length * bar) / 2,
        bottom + 16,
        `font-size="11" fill="${ink}"`,
      ),
    );
  });
  parts.push(
    `<line x1="${left}" y1="${num(bottom)}" x2="${num(width - 10)}" y2="${num(bottom)}" stroke="${faint}"/>`,
  );
  const height = bottom + 16 + 16 * 2 + 6;
  return [...root(width, height, title), ...parts, '</svg>', ''].join('\n');
}

/**
 * Lines on log-log axes, one colour per series name and a dash per `style`.
 * @param {{ title: string, note: string, xLabel: string, yLabel: string,
 *   series: { name: string, style: string, points: number[][] }[],
 *   styles: { name: string, dash: string }[] }} chart
 */
export function logLogChart({ title, note, xLabel, yLabel, series, styles }) {
  const left = 64,
    plotWidth = 560,
    plotHeight = 360;
  const names = [...new Set(series.map((s) => s.name))];
  const nameColours = colours(names);
  const colourOf = (name) => nameColours[names.indexOf(name)].colour;
  const dashOf = (style) => styles.find((s) => s.name === style)?.dash ?? '';
  const all = series.flatMap((s) => s.points);
  const decades = (values) => [
    Math.floor(Math.log10(Math.min(...values)) + 1e-9),
    Math.ceil(Math.log10(Math.max(...values)) - 1e-9),
  ];
  const [x0, x1] = decades(all.map((p) => p[0]));
  const [y0, y1] = decades(all.map((p) => p[1]));
  const key = legend(
    [
      ...names.map((name) => ({
        name,
        swatch: (x, y) =>
          `<line x1="${num(x)}" y1="${num(y)}" x2="${num(x + 20)}" y2="${num(y)}" stroke="${colourOf(name)}" stroke-width="3"/>`,
      })),
      ...styles.map(({ name, dash }) => ({
        name,
        swatch: (x, y) =>
          `<line x1="${num(x)}" y1="${num(y)}" x2="${num(x + 20)}" y2="${num(y)}" stroke="${ink}" stroke-width="2"${dash ? ` stroke-dasharray="${dash}"` : ''}/>`,
      })),
    ],
    left,
    40,
    plotWidth,
  );
  const top = 40 + key.height + 12;
  const bottom = top + plotHeight;
  const px = (v) => left + ((Math.log10(v) - x0) / (x1 - x0 || 1)) * plotWidth;
  const py = (v) => bottom - ((Math.log10(v) - y0) / (y1 - y0 || 1)) * plotHeight;
  const width = left + plotWidth + 30;
  const power = (e) => (e >= 0 && e <= 3 ? String(10 ** e) : `1e${e}`);
  const parts = [
    `<text x="${num(width / 2)}" y="22" text-anchor="middle" ${font} font-size="15" fill="${ink}">${escapeXml(title)}</text>`,
    ...key.parts,
  ];
  for (let e = x0; e <= x1; e++)
    parts.push(
      `<line x1="${num(px(10 ** e))}" y1="${num(top)}" x2="${num(px(10 ** e))}" y2="${num(bottom)}" stroke="#eceff1"/>`,
      `<text x="${num(px(10 ** e))}" y="${num(bottom + 16)}" text-anchor="middle" ${font} font-size="11" fill="${faint}">${power(e)}</text>`,
    );
  for (let e = y0; e <= y1; e++)
    parts.push(
      `<line x1="${left}" y1="${num(py(10 ** e))}" x2="${num(left + plotWidth)}" y2="${num(py(10 ** e))}" stroke="#eceff1"/>`,
      `<text x="${left - 6}" y="${num(py(10 ** e) + 4)}" text-anchor="end" ${font} font-size="11" fill="${faint}">${e < 0 ? 10 ** e : power(e)}</text>`,
    );
  parts.push(
    `<rect x="${left}" y="${num(top)}" width="${plotWidth}" height="${plotHeight}" fill="none" stroke="${faint}"/>`,
    `<text x="${num(left + plotWidth / 2)}" y="${num(bottom + 34)}" text-anchor="middle" ${font} font-size="12" fill="${ink}">${escapeXml(xLabel)}</text>`,
    `<text transform="translate(16 ${num((top + bottom) / 2)}) rotate(-90)" text-anchor="middle" ${font} font-size="12" fill="${ink}">${escapeXml(yLabel)}</text>`,
  );
  for (const s of series) {
    const dash = dashOf(s.style);
    const path = s.points.map(([x, y]) => `${num(px(x))},${num(py(y))}`).join(' ');
    parts.push(
      `<polyline points="${path}" fill="none" stroke="${colourOf(s.name)}" stroke-width="2"${dash ? ` stroke-dasharray="${dash}"` : ''}><title>${escapeXml(`${s.name}, ${s.style}`)}</title></polyline>`,
      ...s.points.map(
        ([x, y]) =>
          `<circle cx="${num(px(x))}" cy="${num(py(y))}" r="3" fill="${colourOf(s.name)}"><title>${escapeXml(`${s.name}, ${s.style}, ${x} points: ${Number(y.toPrecision(3))} ms`)}</title></circle>`,
      ),
    );
  }
  const noteLines = wrap(note, 96);
  parts.push(textLines(noteLines, width / 2, bottom + 56, `font-size="11" fill="${faint}"`));
  const height = bottom + 56 + 16 * noteLines.length;
  return [...root(width, height, title), ...parts, '</svg>', ''].join('\n');
}
