/**
 * The flags every headless Debian Chromium of the project runs with (the machine notes'): no
 * sandbox, no GPU, no network of its own. The browser tests and `npm run lighthouse` share them.
 */
export const CHROMIUM_FLAGS: readonly string[] = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
];
