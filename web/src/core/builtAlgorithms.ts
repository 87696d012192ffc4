// The algorithm list of the core this page was built with (written by
// .ci/algorithm-list.mjs from the native CLI's `recurve algorithms --format json`, checked
// there against the wasm module's own list), so that the page can be built while its
// worker is still loading the core. RecurveClient.open checks it against the core's own.
// Each entry also holds its descriptor's About texts, which the wasm build leaves out.
import list from './generated/algorithms.json';
import type { AlgorithmAbout, AlgorithmInfo } from './types';

/** An entry of the generated list: the descriptor and its About texts. */
interface Listed extends AlgorithmInfo {
  about: { summary: string; source: string; params: { name: string; whenToChange: string }[] };
}

/** Type-checks the generated list: an entry without one of the facts fails the build. */
const listed: Listed[] = list;

/** The descriptors as the wasm module lists them. */
export const builtAlgorithms: AlgorithmInfo[] = listed.map((entry) => {
  const info: AlgorithmInfo & { about?: Listed['about'] } = { ...entry };
  delete info.about;
  return info;
});

const abouts = new Map<string, AlgorithmAbout>(
  listed.map(({ id, about }) => [
    id,
    {
      summary: about.summary,
      source: about.source,
      params: Object.fromEntries(about.params.map((p) => [p.name, p.whenToChange])),
    },
  ]),
);

/** The About texts of an algorithm of the list; an id it does not have is an error. */
export function aboutOf(id: string): AlgorithmAbout {
  const about = abouts.get(id);
  if (!about) throw new Error(`the algorithm list has no algorithm ${id}`);
  return about;
}
