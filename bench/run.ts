/**
 * `npm run bench -- NAME [--json] [options]`: runs one benchmark from bench/NAME.ts. Each
 * benchmark prints a table, and with --json one JSON object on its last line.
 */
const BENCHES: Record<string, () => Promise<{ run(args: string[]): Promise<void> }>> = {
  blend: () => import('./blend.ts'),
  navmesh: () => import('./navmesh.ts'),
  crowd: () => import('./crowd.ts'),
  choreographers: () => import('./choreographers.ts'),
  fullstack: () => import('./fullstack.ts'),
};

const [benchName, ...args] = process.argv.slice(2);
const load = benchName ? BENCHES[benchName] : undefined;
if (!load) {
  console.error(`usage: npm run bench -- <${Object.keys(BENCHES).join('|')}> [--json]`);
  process.exit(2);
}
const mod = await load();
await mod.run(args);
export {};
