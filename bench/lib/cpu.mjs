// How busy the machine is, split into the benchmark's own work and everything else, from Linux's
// /proc: the load average counts the benchmark too (on 2 cores its browser alone keeps the
// 1-minute figure near 4), so it cannot tell a quiet machine from a busy one. What can is the CPU
// time that other processes used.
//
// Other work is counted directly, every second: the CPU time (utime + stime) that each process
// not under this node process used since the last reading (one seen for the first time counts
// from its start), plus the host's steal time (another guest holding the core is other work too).
// The benchmark's work is the rest of the machine's non-idle time in /proc/stat. Counting it
// directly instead would lose the time of its short-lived processes and of those handed to init
// when their parent exits (the browser's, when it closes). What a process uses in its last second
// before it exits is not seen. All in clock ticks (USER_HZ, 100 a second on Linux).
import {readFileSync, readdirSync} from 'node:fs';

const TICKS_PER_SECOND = 100;

// [non-idle ticks, steal ticks] of the whole machine
function machineTicks() {
  const [, ...fields] = readFileSync('/proc/stat', 'utf8').split('\n', 1)[0].trim().split(/\s+/);
  // user nice system idle iowait irq softirq steal (guest time is inside user already); not idle
  // or iowait
  const [user, nice, system, , , irq, softirq, steal = 0] = fields.map(Number);
  return [user + nice + system + irq + softirq + steal, steal];
}

// The whole machine's CPU time so far (every process, the benchmark's own included), in ms: the
// difference of two readings is the work a page load needed, whichever process or thread did it
// (the browser's GPU process and SwiftShader's threads among them).
export const machineBusyMs = () => machineTicks()[0] * 1000 / TICKS_PER_SECOND;

// pid -> {parent, start (ticks after boot, to tell a reused pid), ticks (utime + stime)}
function processes() {
  const all = new Map();
  for (const name of readdirSync('/proc')) {
    if (!/^\d+$/.test(name)) continue;
    let stat;
    try {
      stat = readFileSync(`/proc/${name}/stat`, 'utf8');
    } catch {
      continue;  // gone meanwhile
    }
    // "pid (comm) state ppid ..." where comm may hold spaces and parentheses: fields after the last ")".
    const fields = stat.slice(stat.lastIndexOf(')') + 2).split(' ');
    all.set(Number(name), {parent: Number(fields[1]), ticks: Number(fields[11]) + Number(fields[12]), start: fields[19]});
  }
  return all;
}

// Starts sampling. stop() returns {ours, others}: for each `windowMs` of the run, how many cores
// (0 to the core count) the benchmark and everything else kept busy.
export function sampleCpu(windowMs = 30000, root = process.pid) {
  const seen = new Map();  // pid -> {start, ticks} at the last reading, of processes not ours
  let others = 0;  // their ticks since the window began
  let first = true;
  const readOthers = () => {
    const all = processes();
    const mine = (pid) => {
      for (let p = pid, steps = 0; p > 0 && steps < 64; p = all.get(p)?.parent ?? 0, ++steps) if (p === root) return true;
      return false;
    };
    for (const [pid, {start, ticks}] of all) {
      if (mine(pid)) continue;
      const before = seen.get(pid);
      if (!first) others += before && before.start === start ? ticks - before.ticks : ticks;
      seen.set(pid, {start, ticks});
    }
    for (const pid of seen.keys()) if (!all.has(pid)) seen.delete(pid);
    first = false;
  };
  readOthers();
  const samples = {ours: [], others: []};
  const reading = () => {
    const [busy, steal] = machineTicks();
    return {at: performance.now(), busy, steal};
  };
  let windowStart = reading();
  const close = () => {
    const now = reading(), seconds = (now.at - windowStart.at) / 1000;
    if (seconds < 1) return;
    const cores = (ticks) => ticks / TICKS_PER_SECOND / seconds;
    const all = cores(now.busy - windowStart.busy), other = Math.min(all, cores(others + now.steal - windowStart.steal));
    samples.others.push(other);
    samples.ours.push(all - other);
    windowStart = now;
    others = 0;
  };
  let next = windowStart.at + windowMs;
  const timer = setInterval(() => {
    readOthers();
    if (performance.now() >= next) close(), next += windowMs;
  }, 1000);
  timer.unref();
  return {
    stop() {
      clearInterval(timer);
      readOthers();
      close();
      return samples;
    },
  };
}
