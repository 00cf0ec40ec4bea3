package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * The rows of a figure against executions, grouped: one line per method and group that has rows,
 * methods in the figures' order and groups increasing, values by attempt count, and the methods
 * that do not execute placed near 0, apart from one another.
 */
class ExecutionPointsTest {

    private static ComparisonRow row(String method, double joints, int attempts, double error) {
        return new ComparisonRow(method, joints, attempts, 1000, error, Double.NaN);
    }

    @Test
    void linesByMethodThenGroup_valuesByAttempts_emptyLinesLeftOut() {
        List<ComparisonRow> rows = List.of(row("closed-loop", 6, 2, 0.4), row("closed-loop", 3, 1, 0.9),
                row("closed-loop", 3, 1, 1.1), row("nearest-neighbour", 3, 0, 2.0), row("closed-loop", 3, 2, 0.2));
        ExecutionPoints grouped = ExecutionPoints.of(rows, ComparisonRow::joints, ComparisonRow::errorPercent);
        assertEquals(List.of(3.0, 6.0), grouped.groups());
        assertEquals(ExecutionPoints.methodOrder(rows), grouped.methods());
        List<ExecutionPoints.Line> lines = grouped.lines();
        assertEquals(3, lines.size(), "nearest-neighbour has no row at 6 joints: " + lines);
        ExecutionPoints.Line closed3 = lines.stream().filter(l -> l.method().equals("closed-loop") && l.group() == 3)
                .findFirst().orElseThrow();
        assertEquals(List.of(0.9, 1.1), closed3.byAttempts().get(1));
        assertEquals(List.of(1, 2), List.copyOf(closed3.byAttempts().keySet()));
        ExecutionPoints.Line nearest = lines.stream().filter(l -> l.method().equals("nearest-neighbour"))
                .findFirst().orElseThrow();
        assertEquals(grouped.layout().atZero(0, 0), grouped.x(nearest, 0));
        assertEquals(grouped.layout().atK(2, 1), grouped.x(lines.stream().filter(l -> l.group() == 6).findFirst()
                .orElseThrow(), 2));
        assertNotEquals(grouped.x(closed3, 1), grouped.x(lines.stream().filter(l -> l.group() == 6).findFirst()
                .orElseThrow(), 1), "groups are dodged apart");
    }
}
