package io.github.cnl.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.tasks.table.DataTable;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

class HeldOutRowsTest {

    private static DataTable numbered(int rows) {
        List<double[]> r = new ArrayList<>();
        for (int i = 0; i < rows; i++) {
            r.add(new double[] {i});
        }
        return DataTable.of("t", List.of("i"), r);
    }

    private static List<Integer> ids(DataTable t) {
        return t.rows().stream().map(r -> (int) r[0]).toList();
    }

    @Property(tries = 100, seed = "909")
    void aSplit_partitionsTheRows_inTheirOrder_seeded(@ForAll long seed, @ForAll @IntRange(min = 2, max = 200) int rows,
            @ForAll @IntRange(min = 1, max = 199) int count) {
        int c = Math.min(count, rows - 1);
        HeldOutRows.Split s = HeldOutRows.split(numbered(rows), c, seed, HeldOutRows.TEST_STREAM);
        assertEquals(c, s.heldOut().rowCount());
        TreeSet<Integer> all = new TreeSet<>(ids(s.kept()));
        all.addAll(ids(s.heldOut()));
        assertEquals(rows, all.size(), "disjoint, and every row in one part");
        assertEquals(ids(s.kept()).stream().sorted().toList(), ids(s.kept()), "the table's order");
        assertEquals(ids(s.heldOut()), ids(HeldOutRows.split(numbered(rows), c, seed, HeldOutRows.TEST_STREAM)
                .heldOut()));
    }

    @Property(tries = 50, seed = "910")
    void folds_holdOutEachRowOnce(@ForAll long seed, @ForAll @IntRange(min = 5, max = 100) int rows,
            @ForAll @IntRange(min = 2, max = 5) int k) {
        List<HeldOutRows.Split> folds = HeldOutRows.folds(numbered(rows), k, seed, HeldOutRows.TUNE_STREAM);
        List<Integer> held = new ArrayList<>();
        for (HeldOutRows.Split f : folds) {
            held.addAll(ids(f.heldOut()));
            assertEquals(rows, f.kept().rowCount() + f.heldOut().rowCount());
            assertTrue(Math.abs(f.heldOut().rowCount() - rows / (double) k) < 1, "folds of equal sizes");
        }
        assertEquals(rows, new TreeSet<>(held).size());
        assertEquals(rows, held.size());
    }
}
