package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

/** The cell map answers as a hash map of the same keys through insertions, removals and growth. */
class CellMapTest {

    @Property(tries = 60, seed = "5")
    void everyOperation_answersAsAHashMap(@ForAll @IntRange(min = 1, max = 4000) int operations,
            @ForAll @IntRange(min = 1, max = 300) int distinctKeys, @ForAll boolean clusteredKeys, @ForAll long seed) {
        SeededRandom random = new SeededRandom(seed);
        CellMap map = new CellMap();
        Map<Long, List<ContextAgent>> expected = new HashMap<>();
        for (int k = 0; k < operations; k++) {
            // clustered keys share their low bits and so collide into long probe runs
            long key = clusteredKeys ? (long) random.nextInt(distinctKeys) << 40 : random.nextInt(distinctKeys);
            int op = random.nextInt(3);
            if (op == 0) {
                List<ContextAgent> list = map.getOrCreate(key);
                assertNotNull(list);
                List<ContextAgent> before = expected.putIfAbsent(key, list);
                if (before != null) {
                    assertSame(before, list, "the cell of " + key + " changed list");
                }
            } else if (op == 1) {
                map.remove(key);
                expected.remove(key);
            } else {
                assertSame(expected.get(key), map.get(key), "cell " + key);
            }
            assertEquals(expected.size(), map.size());
        }
        for (Map.Entry<Long, List<ContextAgent>> e : expected.entrySet()) {
            assertSame(e.getValue(), map.get(e.getKey()));
        }
        Map<List<ContextAgent>, Boolean> held = new IdentityHashMap<>();
        for (List<ContextAgent> list : map.slots()) {
            if (list != null) {
                held.put(list, true);
            }
        }
        Map<List<ContextAgent>, Boolean> wanted = new IdentityHashMap<>();
        for (List<ContextAgent> list : expected.values()) {
            wanted.put(list, true);
        }
        assertEquals(wanted.keySet(), held.keySet());
    }

    @Property(tries = 20, seed = "6")
    void removingEveryCell_leavesAnEmptyMap(@ForAll @IntRange(min = 1, max = 500) int count) {
        CellMap map = new CellMap();
        List<Long> keys = new ArrayList<>();
        for (int k = 0; k < count; k++) {
            long key = (long) k * 0x9E3779B97F4A7C15L;
            keys.add(key);
            map.getOrCreate(key);
        }
        for (long key : keys) {
            map.remove(key);
            assertNull(map.get(key));
        }
        assertEquals(0, map.size());
        for (List<ContextAgent> list : map.slots()) {
            assertNull(list);
        }
    }
}
