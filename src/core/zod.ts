/**
 * zod, configured once for the whole project: jitless, so validators never build code with
 * `new Function` (a strict Content-Security-Policy forbids it, and links are data). Every
 * schema imports `z` from here, never from 'zod' directly.
 */
import { z } from 'zod';

z.config({ jitless: true });

export { z };
