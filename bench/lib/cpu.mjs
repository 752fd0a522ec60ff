// How busy the machine is, split into the benchmark's own work and everything else, from Linux's
// /proc: the load average counts the benchmark too (on 2 cores its browser alone keeps the
// 1-minute figure near 3.5), so it cannot tell a quiet machine from a busy one. What can is the CPU
// time that processes outside the benchmark used.
//
// The benchmark's work is the CPU time of this node process and every process under it (the
// browser and its helpers, the native renderer, the builds), counted with the time of children
// that have exited and were waited for (cutime, cstime): a closed browser page's renderer still
// counts. The machine's is the non-idle time in /proc/stat. Both are in clock ticks (USER_HZ,
// 100 a second on Linux).
import {readFileSync, readdirSync} from 'node:fs';

const TICKS_PER_SECOND = 100;

function machineBusyTicks() {
  const [, ...fields] = readFileSync('/proc/stat', 'utf8').split('\n', 1)[0].trim().split(/\s+/);
  // user nice system idle iowait irq softirq steal (guest time is inside user already); not idle
  // or iowait
  const [user, nice, system, , , irq, softirq, steal = 0] = fields.map(Number);
  return user + nice + system + irq + softirq + steal;
}

// utime + stime + cutime + cstime of `root` and every live process under it.
function treeTicks(root) {
  const processes = new Map();  // pid -> {parent, ticks}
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
    const [utime, stime, cutime, cstime] = fields.slice(11, 15).map(Number);
    processes.set(Number(name), {parent: Number(fields[1]), ticks: utime + stime + cutime + cstime});
  }
  let ticks = 0;
  for (const [pid, {ticks: own}] of processes) {
    for (let p = pid, steps = 0; p > 0 && steps < 64; p = processes.get(p)?.parent ?? 0, ++steps) {
      if (p === root) {
        ticks += own;
        break;
      }
    }
  }
  return ticks;
}

// Starts sampling every `intervalMs`. stop() returns {ours, others}: for each interval, how many
// cores (0 to the core count) the benchmark and everything else kept busy.
export function sampleCpu(intervalMs = 30000, root = process.pid) {
  const read = () => ({at: performance.now(), busy: machineBusyTicks(), ours: treeTicks(root)});
  const samples = {ours: [], others: []};
  let last = read();
  const take = () => {
    const now = read(), seconds = (now.at - last.at) / 1000;
    if (seconds <= 0.5) return;
    const ours = (now.ours - last.ours) / TICKS_PER_SECOND / seconds;
    const all = (now.busy - last.busy) / TICKS_PER_SECOND / seconds;
    samples.ours.push(ours);
    samples.others.push(Math.max(0, all - ours));
    last = now;
  };
  const timer = setInterval(take, intervalMs);
  timer.unref();
  return {
    stop() {
      clearInterval(timer);
      take();
      return samples;
    },
  };
}
