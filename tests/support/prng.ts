/** The model's seeded PRNG (mulberry32), so a failing soak run can be replayed. */
export { prng } from '../../src/model/exercise/prng.ts';
