// A page's JS heap after a full collection, from a CDP heap snapshot, summed by what each node is:
// so a test can tell objects the page keeps (a leak) from V8's own: the code it compiles and
// re-optimises as a run goes on, and its internal caches and lists (named "system / ..."), which
// grow for a while and then stop, and are not the page's doing.

import type { CDPSession } from '@playwright/test';

export interface HeapSummary {
  /** Self sizes of every node, bytes. */
  totalBytes: number;
  /** Of which V8's own: compiled code and its metadata (node type "code"), and its "system / ..." internals. */
  engineBytes: number;
  /** Bytes and node count by "type:name" (strings pooled as "(string)"). */
  byKind: Map<string, { count: number; bytes: number }>;
}

interface RawSnapshot {
  snapshot: { meta: { node_fields: string[]; node_types: [string[], ...unknown[]] } };
  nodes: number[];
  strings: string[];
}

export async function heapSummary(cdp: CDPSession): Promise<HeapSummary> {
  await cdp.send('HeapProfiler.collectGarbage');
  const chunks: string[] = [];
  const onChunk = (event: { chunk: string }): void => {
    chunks.push(event.chunk);
  };
  cdp.on('HeapProfiler.addHeapSnapshotChunk', onChunk);
  await cdp.send('HeapProfiler.takeHeapSnapshot', { reportProgress: false });
  cdp.off('HeapProfiler.addHeapSnapshotChunk', onChunk);
  const raw = JSON.parse(chunks.join('')) as RawSnapshot;
  const fields = raw.snapshot.meta.node_fields;
  const types = raw.snapshot.meta.node_types[0];
  const stride = fields.length;
  const typeAt = fields.indexOf('type');
  const nameAt = fields.indexOf('name');
  const sizeAt = fields.indexOf('self_size');
  const summary: HeapSummary = { totalBytes: 0, engineBytes: 0, byKind: new Map() };
  for (let node = 0; node < raw.nodes.length; node += stride) {
    const type = types[raw.nodes[node + typeAt]!]!;
    const bytes = raw.nodes[node + sizeAt]!;
    const name = type.endsWith('string') ? '(string)' : (raw.strings[raw.nodes[node + nameAt]!] ?? '').slice(0, 80);
    const key = `${type}:${name}`;
    const kind = summary.byKind.get(key) ?? { count: 0, bytes: 0 };
    kind.count++;
    kind.bytes += bytes;
    summary.byKind.set(key, kind);
    summary.totalBytes += bytes;
    if (type === 'code' || name.startsWith('system / ')) summary.engineBytes += bytes;
  }
  return summary;
}

/** The kinds that grew most from `before` to `after`, as lines for a failure message. */
export function largestGrowth(before: HeapSummary, after: HeapSummary, lines = 12): string {
  return [...after.byKind]
    .map(([key, { count, bytes }]) => ({ key, count: count - (before.byKind.get(key)?.count ?? 0), bytes: bytes - (before.byKind.get(key)?.bytes ?? 0) }))
    .filter(({ bytes }) => bytes > 0)
    .sort((a, b) => b.bytes - a.bytes)
    .slice(0, lines)
    .map(({ key, count, bytes }) => `+${bytes} B, ${count >= 0 ? '+' : ''}${count} nodes: ${key}`)
    .join('\n');
}
