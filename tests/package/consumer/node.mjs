// The Node consumer: imports the installed package and prints its report as JSON.
import * as recurve from 'recurve';
import { consume } from './circle.mjs';

const report = await consume(recurve);
report.resolvedFrom = import.meta.resolve('recurve');
console.log(JSON.stringify(report));
