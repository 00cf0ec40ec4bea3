package io.github.cnl.core;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class BorderMoveTest {

    @Test
    void exclude_movesTheBorderThatRemovesTheLeastVolume() {
        // [0,10] x [0,4], P = (9, 1): moving end_0 to 9 removes 1/10 of the box, moving start_1 to 1 removes 1/4.
        ValidityBox box = new ValidityBox(new double[] {0, 0}, new double[] {10, 4});
        int moved = BorderMove.exclude(box, new double[] {9, 1});
        assertEquals(0, moved);
        assertEquals(Math.nextDown(9.0), box.end(0));
        assertEquals(0, box.start(0));
        assertEquals(0, box.start(1));
        assertEquals(4, box.end(1));
    }

    @Test
    void exclude_prefersTheOtherPerceptionWhenItRemovesLess() {
        // P = (5, 3.9): perception 0 would lose half its length, perception 1 only 0.1 / 4.
        ValidityBox box = new ValidityBox(new double[] {0, 0}, new double[] {10, 4});
        assertEquals(1, BorderMove.exclude(box, new double[] {5, 3.9}));
        assertEquals(Math.nextDown(3.9), box.end(1));
        assertEquals(10, box.end(0));
    }

    @Test
    void exclude_movesTheStartWhenItIsNearer() {
        ValidityBox box = new ValidityBox(new double[] {2}, new double[] {10});
        BorderMove.exclude(box, new double[] {3});
        assertEquals(Math.nextUp(3.0), box.start(0));
        assertEquals(10, box.end(0));
    }

    @Test
    void exclude_movesTheEndWhenBothBordersAreAsNear() {
        ValidityBox box = new ValidityBox(new double[] {0}, new double[] {10});
        BorderMove.exclude(box, new double[] {5});
        assertEquals(0, box.start(0));
        assertEquals(Math.nextDown(5.0), box.end(0));
    }

    @Test
    void exclude_tieBetweenPerceptions_goesToTheLowest() {
        // Both perceptions would lose the same fraction (1/4).
        ValidityBox box = new ValidityBox(new double[] {0, 0}, new double[] {4, 8});
        assertEquals(0, BorderMove.exclude(box, new double[] {3, 6}));
    }
}
