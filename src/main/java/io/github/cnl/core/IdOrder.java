package io.github.cnl.core;

import java.util.Arrays;
import java.util.List;

/**
 * Sorts a run of contexts by id: the ids and positions packed into one {@code long} each and sorted as
 * primitives, with buffers kept from one sort to the next (a comparator sort of the list itself boxes
 * and calls through an interface for every comparison). Not thread-safe: an index owns one.
 */
final class IdOrder {

    /** Bits of a packed key that hold the position in the run. */
    private static final int POSITION_BITS = 24;
    private static final long POSITION_MASK = (1L << POSITION_BITS) - 1;
    private static final long MAX_PACKED_ID = (1L << (Long.SIZE - 1 - POSITION_BITS)) - 1;

    private long[] keys = new long[64];
    private ContextAgent[] run = new ContextAgent[64];

    /**
     * Sorts {@code list[from, to)} by increasing id (ids are unique).
     *
     * @param list the contexts (modified in that range only)
     * @param from the first position of the run
     * @param to the position after its last
     */
    void sort(List<ContextAgent> list, int from, int to) {
        int size = to - from;
        if (size > POSITION_MASK) {
            list.subList(from, to).sort((x, y) -> Long.compare(x.id(), y.id()));
            return;
        }
        if (size > keys.length) {
            int capacity = Math.max(size, 2 * keys.length);
            keys = new long[capacity];
            run = new ContextAgent[capacity];
        }
        for (int k = 0; k < size; k++) {
            ContextAgent c = list.get(from + k);
            long id = c.id();
            if (id < 0 || id > MAX_PACKED_ID) {
                Arrays.fill(run, 0, k, null);
                list.subList(from, to).sort((x, y) -> Long.compare(x.id(), y.id()));
                return;
            }
            keys[k] = (id << POSITION_BITS) | k;
            run[k] = c;
        }
        Arrays.sort(keys, 0, size);
        for (int k = 0; k < size; k++) {
            list.set(from + k, run[(int) (keys[k] & POSITION_MASK)]);
        }
        Arrays.fill(run, 0, size, null);
    }
}
