/**
 * The inspector's per-bone table for a character (issue 8, "a per-bone view of which
 * choreographers contribute to the final pose and by what weight"): one row per joint, each
 * contributing choreographer with its share at the output, passive transformers seen through
 * (src/editor/viewer/contributions.ts), in the colours of the viewport's ghost skeletons.
 * Refreshed with the running frame.
 */
import { useMemo, useState } from 'react';
import { choreographerCssColor, contributionRows } from '../viewer/index.ts';
import { useRunner } from './session-context.ts';

/** The contributions table of character `id` in the running simulation. */
export function ContributionsTable({ id }: { readonly id: string }) {
  const sim = useRunner((s) => s.sim);
  const frame = useRunner((s) => s.frame);
  const [open, setOpen] = useState(false);
  const c = sim?.world.character(id);
  // Rows are made only while the table is open (they are rebuilt each frame: shares move with the parameters).
  const rows = useMemo(() => (open && c !== undefined ? contributionRows(c.coordinator, c.skeleton) : []), [open, c, frame]);
  if (c === undefined) return null;
  return (
    <details className="ed-contrib" data-testid="insp-contributions" open={open} onToggle={(e) => setOpen(e.currentTarget.open)}>
      <summary>Contributions per bone</summary>
      <table>
        <tbody>
          {rows.map((r) => (
            <tr key={r.joint} data-testid={`insp-contrib-${r.joint}`}>
              <th>{r.joint}</th>
              <td>
                {Object.entries(r.effective).sort((a, b) => b[1] - a[1]).map(([chor, share]) => (
                  <span key={chor} className="ed-contrib-share" style={{ borderColor: choreographerCssColor(chor) }} data-choreographer={chor} data-share={share.toFixed(3)}>
                    {chor} {(share * 100).toFixed(share < 0.1 ? 1 : 0)}%
                  </span>
                ))}
              </td>
            </tr>
          ))}
        </tbody>
      </table>
    </details>
  );
}
