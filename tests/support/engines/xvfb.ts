import { type ChildProcess, spawn } from 'node:child_process';
import { requireProgram } from './index.ts';

export const XVFB = '/usr/bin/Xvfb';

export interface Display {
  /** The value for DISPLAY, e.g. ':99'. */
  readonly name: string;
  stop(): Promise<void>;
}

/**
 * A virtual X display for a browser that needs one (WebKitGTK's MiniBrowser). Xvfb picks a free
 * display number itself and writes it to the pipe given by -displayfd, so two test files can
 * each start one at the same time. The screen is larger than any viewport the tests ask for.
 */
export function startDisplay(): Promise<Display> {
  requireProgram(XVFB, 'Xvfb', 'xvfb');
  const xvfb = spawn(XVFB, ['-displayfd', '3', '-screen', '0', '1920x1200x24', '-nolisten', 'tcp'], {
    stdio: ['ignore', 'ignore', 'pipe', 'pipe'],
  });
  killOnExit(xvfb);
  return new Promise((resolve, reject) => {
    let stderr = '';
    let number = '';
    xvfb.stderr!.on('data', (d: Buffer) => (stderr += d.toString()));
    xvfb.once('error', reject);
    xvfb.once('exit', (code) => reject(new Error(`Xvfb exited (${code}) before it was ready: ${stderr.trim().slice(-500)}`)));
    xvfb.stdio[3]!.on('data', (d: Buffer) => {
      number += d.toString();
      if (!number.includes('\n')) return;
      resolve({
        name: `:${number.trim()}`,
        stop: () => stopProcess(xvfb),
      });
    });
  });
}

/** Children that outlive a crashed test worker would pile up: end them when this process ends. */
export function killOnExit(child: ChildProcess): void {
  const kill = () => {
    if (child.exitCode === null && child.signalCode === null) child.kill('SIGKILL');
  };
  process.once('exit', kill);
  child.once('exit', () => process.off('exit', kill));
}

/** SIGTERM, then SIGKILL if it is still there after two seconds; resolves when it has exited. */
export function stopProcess(child: ChildProcess): Promise<void> {
  if (child.exitCode !== null || child.signalCode !== null) return Promise.resolve();
  return new Promise((resolve) => {
    const force = setTimeout(() => child.kill('SIGKILL'), 2000);
    child.once('exit', () => {
      clearTimeout(force);
      resolve();
    });
    child.kill('SIGTERM');
  });
}
