package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class ShardSpecTest {

    @Test
    void parse_readsIndexAndCount() {
        assertEquals(new ShardSpec(2, 8), ShardSpec.parse("2/8"));
        assertEquals(ShardSpec.WHOLE, ShardSpec.parse(" 1/1 "));
        assertTrue(ShardSpec.WHOLE.isWhole());
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "2", "0/4", "5/4", "1/0", "a/b", "1/2/3", "-1/2"})
    void parse_malformed_throws(String text) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> ShardSpec.parse(text));
        assertTrue(e.getMessage().startsWith("shard "), e.getMessage());
    }

    @Test
    void select_dealsPositionsInTurn() {
        List<Integer> all = List.of(0, 1, 2, 3, 4, 5, 6);
        assertEquals(List.of(0, 3, 6), new ShardSpec(1, 3).select(all));
        assertEquals(List.of(1, 4), new ShardSpec(2, 3).select(all));
        assertEquals(List.of(2, 5), new ShardSpec(3, 3).select(all));
    }

    @Property
    void select_partsAreDisjointAndCoverTheWhole(@ForAll @IntRange(min = 0, max = 200) int size,
            @ForAll @IntRange(min = 1, max = 20) int count) {
        List<Integer> all = new ArrayList<>();
        for (int i = 0; i < size; i++) {
            all.add(i);
        }
        Set<Integer> union = new HashSet<>();
        int total = 0;
        for (int i = 1; i <= count; i++) {
            List<Integer> part = new ShardSpec(i, count).select(all);
            total += part.size();
            union.addAll(part);
        }
        assertEquals(size, total);
        assertEquals(new HashSet<>(all), union);
    }
}
