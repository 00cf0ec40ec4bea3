package io.github.cnl.core;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The cells of a {@link Grid}: a map from a cell's key to the list of its contexts, by open
 * addressing with linear probing on primitive keys, so that registering a context in its cells and
 * answering a query box neither box a key nor allocate a map entry. The keys come already mixed
 * ({@link Grid}'s keys go through the SplitMix64 finaliser), so their low bits pick the slot. A
 * removal shifts the entries that follow back into place (no tombstones). Its order of iteration is
 * the order of the slots, which depends on the keys and the history of the table; a {@link Grid}
 * does not depend on it beyond {@link ContextIndex#queryInAnyOrder}'s contract. Not thread-safe.
 */
final class CellMap {

    private static final int INITIAL_CAPACITY = 16;

    private long[] keys = new long[INITIAL_CAPACITY];
    @SuppressWarnings("unchecked")
    private List<ContextAgent>[] values = new List[INITIAL_CAPACITY];
    private int size;

    /** @return the number of cells held */
    int size() {
        return size;
    }

    /** @return the list of the cell {@code key}, or null if the cell holds none */
    List<ContextAgent> get(long key) {
        int mask = keys.length - 1;
        for (int at = slot(key, mask); ; at = (at + 1) & mask) {
            List<ContextAgent> v = values[at];
            if (v == null) {
                return null;
            }
            if (keys[at] == key) {
                return v;
            }
        }
    }

    /** @return the list of the cell {@code key}, a new empty one if the cell held none */
    List<ContextAgent> getOrCreate(long key) {
        int mask = keys.length - 1;
        int at = slot(key, mask);
        while (true) {
            List<ContextAgent> v = values[at];
            if (v == null) {
                break;
            }
            if (keys[at] == key) {
                return v;
            }
            at = (at + 1) & mask;
        }
        List<ContextAgent> created = new ArrayList<>(4);
        keys[at] = key;
        values[at] = created;
        size++;
        if (2 * size > keys.length) {
            grow();
        }
        return created;
    }

    /** Forgets the cell {@code key} if held. */
    void remove(long key) {
        int mask = keys.length - 1;
        int at = slot(key, mask);
        while (true) {
            if (values[at] == null) {
                return;
            }
            if (keys[at] == key) {
                break;
            }
            at = (at + 1) & mask;
        }
        size--;
        // Backward-shift deletion: move back every entry of the run that the hole would cut off.
        int hole = at;
        for (int next = (hole + 1) & mask; values[next] != null; next = (next + 1) & mask) {
            int home = slot(keys[next], mask);
            boolean reachable = hole <= next ? hole < home && home <= next : hole < home || home <= next;
            if (!reachable) {
                keys[hole] = keys[next];
                values[hole] = values[next];
                hole = next;
            }
        }
        values[hole] = null;
        keys[hole] = 0;
    }

    /** @return the lists of the cells, in slot order, with nulls for empty slots (not to be modified) */
    List<ContextAgent>[] slots() {
        return values;
    }

    private static int slot(long key, int mask) {
        return (int) key & mask;
    }

    @SuppressWarnings("unchecked")
    private void grow() {
        long[] oldKeys = keys;
        List<ContextAgent>[] oldValues = values;
        int capacity = 2 * oldKeys.length;
        keys = new long[capacity];
        values = new List[capacity];
        int mask = capacity - 1;
        for (int k = 0; k < oldKeys.length; k++) {
            if (oldValues[k] != null) {
                int at = slot(oldKeys[k], mask);
                while (values[at] != null) {
                    at = (at + 1) & mask;
                }
                keys[at] = oldKeys[k];
                values[at] = oldValues[k];
            }
        }
        Arrays.fill(oldValues, null);
    }
}
