package io.github.cnl.tasks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class ProtocolTest {

    @Test
    void paper_is1000Then200GoalsOpenLoop() {
        Protocol p = Protocol.paper();
        assertEquals(new Protocol(1000, 200, 1), p);
        assertTrue(p.openLoop());
        assertEquals(p, Protocol.builder().build());
    }

    @Test
    void builder_setsEachCount() {
        Protocol p = Protocol.builder().learningCycles(50).exploitationCycles(7).attempts(5).build();
        assertEquals(new Protocol(50, 7, 5), p);
        assertFalse(p.openLoop());
    }

    @Test
    void outOfRangeCounts_areRefusedByName() {
        assertEquals("learningCycles must be >= 1, got 0",
                assertThrows(IllegalArgumentException.class, () -> new Protocol(0, 1, 1)).getMessage());
        assertEquals("exploitationCycles must be >= 1, got -2",
                assertThrows(IllegalArgumentException.class, () -> new Protocol(1, -2, 1)).getMessage());
        assertEquals("attempts must be >= 1 (1: open loop), got 0",
                assertThrows(IllegalArgumentException.class, () -> new Protocol(1, 1, 0)).getMessage());
        Protocol.Builder b = Protocol.builder();
        assertThrows(IllegalArgumentException.class, () -> b.attempts(0));
        assertThrows(IllegalArgumentException.class, () -> b.learningCycles(-1));
        assertThrows(IllegalArgumentException.class, () -> b.exploitationCycles(0));
        assertEquals(Protocol.paper(), b.build(), "a refused setter leaves the builder unchanged");
    }
}
