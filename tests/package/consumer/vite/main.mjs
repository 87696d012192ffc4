// The Vite consumer: bundled by `vite build` with no configuration.
import * as recurve from 'recurve';
import { consume } from '../circle.mjs';

consume(recurve).then(
  (report) => {
    document.body.dataset.report = JSON.stringify(report);
  },
  (error) => {
    document.body.dataset.report = JSON.stringify({ failed: String(error) });
  },
);
