package io.github.cnl.tasks;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class QueryAnswerTest {

    @Test
    void query_copiesInAndOut() {
        int[] idx = {2, 0};
        double[] val = {1.5, -2};
        Query q = new Query(idx, val);
        idx[0] = 9;
        val[0] = 9;
        assertArrayEquals(new int[] {2, 0}, q.givenIndices());
        q.givenValues()[0] = 7;
        assertArrayEquals(new double[] {1.5, -2}, q.givenValues());
        assertEquals(2, q.size());
        assertEquals(new Query(new int[] {2, 0}, new double[] {1.5, -2}), q);
        assertNotEquals(new Query(new int[] {0, 2}, new double[] {1.5, -2}), q);
    }

    @Test
    void query_refusesMalformedInput() {
        assertEquals("givenIndices must name at least one perception, got none",
                assertThrows(IllegalArgumentException.class, () -> new Query(new int[0], new double[0])).getMessage());
        assertEquals("givenIndices and givenValues must have the same length, got 1 and 2",
                assertThrows(IllegalArgumentException.class,
                        () -> new Query(new int[] {0}, new double[] {1, 2})).getMessage());
        assertEquals("givenIndices[1] must be >= 0, got -1",
                assertThrows(IllegalArgumentException.class,
                        () -> new Query(new int[] {0, -1}, new double[] {1, 2})).getMessage());
        assertEquals("givenIndices names perception 3 twice; each index may appear once",
                assertThrows(IllegalArgumentException.class,
                        () -> new Query(new int[] {3, 3}, new double[] {1, 2})).getMessage());
        assertEquals("givenValues[0] must be finite, got NaN",
                assertThrows(IllegalArgumentException.class,
                        () -> new Query(new int[] {0}, new double[] {Double.NaN})).getMessage());
    }

    @Test
    void answer_copiesAndIndexes() {
        double[] p = {1, 2, 3};
        double[] o = {4, 5};
        Answer a = new Answer(p, o);
        p[0] = 0;
        o[0] = 0;
        assertEquals(1, a.perception(0));
        assertEquals(4, a.output(0));
        assertEquals(5, a.output(1));
        a.outputs()[1] = 0;
        assertEquals(5, a.output(1));
        assertEquals(new Answer(new double[] {1, 2, 3}, new double[] {4, 5}), a);
        assertThrows(IndexOutOfBoundsException.class, () -> a.output(2));
        assertThrows(IndexOutOfBoundsException.class, () -> a.perception(-1));
        assertThrows(IllegalArgumentException.class, () -> new Answer(new double[] {1}, new double[0]));
    }
}
