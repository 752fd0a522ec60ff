// Medians with their spread, and ratios of paired runs.
export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  const n = sorted.length;
  if (!n) return NaN;
  return n % 2 ? sorted[(n - 1) / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
}

// {median, min, max, n} of a list of numbers.
export function summary(values) {
  return {median: median(values), min: Math.min(...values), max: Math.max(...values), n: values.length};
}

// a[i] / b[i] for runs made side by side (round i), summarised.
export function pairedRatio(a, b) {
  const n = Math.min(a.length, b.length);
  const ratios = [];
  for (let i = 0; i < n; ++i) ratios.push(a[i] / b[i]);
  return summary(ratios);
}

export const fmt = (value, digits = 0) => (Number.isFinite(value) ? value.toFixed(digits) : '–');
// "412 [380–455]"
export const spread = (s, digits = 0) => `${fmt(s.median, digits)} [${fmt(s.min, digits)}–${fmt(s.max, digits)}]`;
