package io.github.cnl.core;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collection;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * A spatial index of the contexts' boxes, so that a cycle finds the valid contexts and the
 * neighbourhood without visiting the whole population.
 *
 * <p>A uniform grid over at most two perceptions: each context is registered in every cell its box
 * overlaps on those perceptions, and a query visits the cells the query box overlaps, then tests the
 * full box. The cell size is the maximum range length (two creation radii) at the last rebuild; the
 * perceptions indexed are those along which the contexts' centres spread most (the fewest
 * contexts per cell, by the sum of squared cell counts). The learner rebuilds the index when a span
 * doubles (the full uselessness pass) and when the population doubles, so both choices follow the
 * data. Query results are sorted by id: the index changes costs, never results.
 */
final class ContextIndex {

    private static final int MAX_INDEXED = 2;
    private static final int CELL_LIMIT = 1 << 29;

    private final int n;
    private int[] dims = new int[0];
    private double[] cellSize = new double[0];
    private final Map<Long, List<ContextAgent>> cells = new HashMap<>();
    private int stamp;
    private int populationAtRebuild;

    ContextIndex(int n) {
        this.n = n;
    }

    /** Rebuilds the grid for the given living contexts and the current maximum range lengths. */
    void rebuild(Collection<ContextAgent> contexts, double[] maxLength) {
        dims = chooseDimensions(contexts, maxLength);
        cellSize = new double[dims.length];
        for (int k = 0; k < dims.length; k++) {
            cellSize[k] = maxLength[dims[k]];
        }
        cells.clear();
        for (ContextAgent c : contexts) {
            register(c);
        }
        populationAtRebuild = contexts.size();
    }

    /** @return whether the population has doubled since the last rebuild */
    boolean outgrown(int population) {
        return population >= 64 && population >= 2 * populationAtRebuild;
    }

    int[] indexedDimensions() {
        return dims.clone();
    }

    private int[] chooseDimensions(Collection<ContextAgent> contexts, double[] maxLength) {
        int count = Math.min(MAX_INDEXED, n);
        if (contexts.isEmpty() || n <= count) {
            int[] d = new int[count];
            for (int k = 0; k < count; k++) {
                d[k] = k;
            }
            return d;
        }
        double[] crowding = new double[n];
        Map<Integer, Integer> counts = new HashMap<>();
        for (int i = 0; i < n; i++) {
            counts.clear();
            for (ContextAgent c : contexts) {
                counts.merge(cell(c.box().centre(i), maxLength[i]), 1, Integer::sum);
            }
            double sum = 0;
            for (int v : counts.values()) {
                sum += (double) v * v;
            }
            crowding[i] = sum;
        }
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) {
            order[i] = i;
        }
        Arrays.sort(order, (a, b) -> crowding[a] != crowding[b] ? Double.compare(crowding[a], crowding[b])
                : Integer.compare(a, b));
        int[] d = new int[count];
        for (int k = 0; k < count; k++) {
            d[k] = order[k];
        }
        Arrays.sort(d);
        return d;
    }

    private static int cell(double v, double size) {
        double c = Math.floor(v / size);
        if (c > CELL_LIMIT) {
            return CELL_LIMIT;
        }
        if (c < -CELL_LIMIT) {
            return -CELL_LIMIT;
        }
        return (int) c;
    }

    /**
     * The map key of cell (a, b): the packed pair through the SplitMix64 finaliser, a bijection of
     * longs, so keys stay unique and {@link Long#hashCode()} spreads them (the packed pair alone
     * hashes to {@code a ^ b}, which collides along diagonals).
     */
    private static long key(int a, int b) {
        long z = ((long) a << 32) | (b & 0xFFFFFFFFL);
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    void add(ContextAgent c) {
        register(c);
    }

    void remove(ContextAgent c) {
        int[] span = c.indexCells();
        forEachCell(span, (k) -> {
            List<ContextAgent> list = cells.get(k);
            if (list != null) {
                list.remove(c);
                if (list.isEmpty()) {
                    cells.remove(k);
                }
            }
        });
    }

    /** Re-registers {@code c} if its box now overlaps other cells. */
    void moved(ContextAgent c) {
        int[] now = cellSpan(c.box());
        if (!Arrays.equals(now, c.indexCells())) {
            remove(c);
            register(c, now);
        }
    }

    private void register(ContextAgent c) {
        register(c, cellSpan(c.box()));
    }

    private void register(ContextAgent c, int[] span) {
        c.setIndexCells(span);
        forEachCell(span, (k) -> cells.computeIfAbsent(k, x -> new ArrayList<>(4)).add(c));
    }

    private int[] cellSpan(ValidityBox box) {
        int[] span = new int[2 * MAX_INDEXED];
        for (int k = 0; k < dims.length; k++) {
            span[2 * k] = cell(box.start(dims[k]), cellSize[k]);
            span[2 * k + 1] = cell(box.end(dims[k]), cellSize[k]);
        }
        return span;
    }

    private interface CellVisitor {
        void visit(long key);
    }

    private void forEachCell(int[] span, CellVisitor visitor) {
        int a0 = span[0];
        int a1 = dims.length > 0 ? span[1] : 0;
        int b0 = dims.length > 1 ? span[2] : 0;
        int b1 = dims.length > 1 ? span[3] : 0;
        for (int a = a0; a <= a1; a++) {
            for (int b = b0; b <= b1; b++) {
                visitor.visit(key(a, b));
            }
        }
    }

    /**
     * Appends to {@code out}, sorted by id, every context whose box intersects {@code [lo, hi]} on
     * every perception (use infinities for unconstrained perceptions).
     */
    void query(double[] lo, double[] hi, List<ContextAgent> out) {
        int start = out.size();
        int mark = ++stamp;
        long cellCount = 1;
        int[] range = new int[2 * MAX_INDEXED];
        for (int k = 0; k < dims.length; k++) {
            int d = dims[k];
            range[2 * k] = Double.isInfinite(lo[d]) ? -CELL_LIMIT : cell(lo[d], cellSize[k]);
            range[2 * k + 1] = Double.isInfinite(hi[d]) ? CELL_LIMIT : cell(hi[d], cellSize[k]);
            cellCount *= (long) range[2 * k + 1] - range[2 * k] + 1;
        }
        if (cellCount > cells.size()) {
            for (List<ContextAgent> list : cells.values()) {
                collect(list, lo, hi, mark, out);
            }
        } else {
            forEachCell(range, (k) -> {
                List<ContextAgent> list = cells.get(k);
                if (list != null) {
                    collect(list, lo, hi, mark, out);
                }
            });
        }
        if (out.size() - start > 1) {
            out.subList(start, out.size()).sort((x, y) -> Long.compare(x.id(), y.id()));
        }
    }

    private static void collect(List<ContextAgent> list, double[] lo, double[] hi, int mark,
            List<ContextAgent> out) {
        for (int j = 0, size = list.size(); j < size; j++) {
            ContextAgent c = list.get(j);
            if (c.visitStamp() != mark) {
                c.setVisitStamp(mark);
                if (!c.isDestroyed() && c.box().intersects(lo, hi)) {
                    out.add(c);
                }
            }
        }
    }
}
