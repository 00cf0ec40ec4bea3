package io.github.cnl.tasks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class TaskDescriptionTest {

    private enum Colour { DARK_RED, BLUE }

    @Test
    void keepsItsOrder_andPrintsAsKeyValues() {
        TaskDescription d = TaskDescription.of("task", "planar", "joints", "6", "armLength", "50");
        assertEquals(List.of("task", "joints", "armLength"), List.copyOf(d.entries().keySet()));
        assertEquals("task=planar, joints=6, armLength=50", d.toString());
        assertEquals("planar", d.task());
        assertEquals("6", d.get("joints"));
        assertEquals(null, d.get("nothing"));
    }

    @Test
    void isACopy_unmodifiable() {
        Map<String, String> map = new LinkedHashMap<>(Map.of("task", "t"));
        TaskDescription d = new TaskDescription(map);
        map.put("x", "1");
        assertEquals(1, d.entries().size());
        assertThrows(UnsupportedOperationException.class, () -> d.entries().put("y", "2"));
    }

    @Test
    void malformedDescriptions_areRefused() {
        assertEquals("a task description needs the key \"task\" naming the kind of task, got [joints]",
                assertThrows(IllegalArgumentException.class, () -> TaskDescription.of("joints", "3")).getMessage());
        assertThrows(IllegalArgumentException.class, () -> TaskDescription.of("task"));
        assertThrows(IllegalArgumentException.class, () -> TaskDescription.of("task", "a", "task", "b"));
        assertThrows(IllegalArgumentException.class, () -> TaskDescription.of("task", "a", "k=v", "b"));
        assertThrows(IllegalArgumentException.class, () -> TaskDescription.of("task", "a", " k", "b"));
        assertThrows(IllegalArgumentException.class, () -> TaskDescription.of("task", "a", "", "b"));
        assertThrows(IllegalArgumentException.class, () -> TaskDescription.of("task", " "));
    }

    @Test
    void numbers_printShortestAndReadBack() {
        assertEquals("50", TaskDescription.number(50.0));
        assertEquals("0.25", TaskDescription.number(0.25));
        assertEquals("-3", TaskDescription.number(-3));
        assertEquals("1.0E20", TaskDescription.number(1e20));
        for (double v : new double[] {0.1, 1.0 / 3, 49.99999999999999, 1e-300, 123456.789}) {
            assertEquals(v, Double.parseDouble(TaskDescription.number(v)));
        }
        assertThrows(IllegalArgumentException.class, () -> TaskDescription.number(Double.NaN));
    }

    @Test
    void reader_readsTypedValuesWithDefaults() {
        DescriptionReader r = TaskDescription.of("task", "t", "n", " 4", "w", "2.5", "c", "dark-red").reader();
        assertEquals(4, r.integer("n", 1, 10));
        assertEquals(2.5, r.positive("w", 1));
        assertEquals(7, r.positive("absent", 7));
        assertEquals(Colour.DARK_RED, r.choice("c", Colour.class, Colour.BLUE));
        assertEquals(Colour.BLUE, r.choice("other", Colour.class, Colour.BLUE));
        assertEquals("fallback", r.string("s", "fallback"));
        r.finish();
    }

    @Test
    void reader_namesTheKeyAndWhatIsAccepted() {
        TaskDescription d = TaskDescription.of("task", "t", "n", "40", "w", "-1", "c", "green", "typo", "1");
        assertEquals("task description (task=t): n must be in [1, 10], got 40",
                assertThrows(IllegalArgumentException.class, () -> d.reader().integer("n", 1, 10)).getMessage());
        assertEquals("task description (task=t): w must be a finite number > 0, got \"-1\"",
                assertThrows(IllegalArgumentException.class, () -> d.reader().positive("w", 1)).getMessage());
        assertEquals("task description (task=t): c must be one of dark-red, blue, got \"green\"",
                assertThrows(IllegalArgumentException.class,
                        () -> d.reader().choice("c", Colour.class, Colour.BLUE)).getMessage());
        assertEquals("task description (task=t): missing key \"m\"",
                assertThrows(IllegalArgumentException.class, () -> d.reader().string("m")).getMessage());
        assertEquals("task description (task=t): w must be a finite number > 0, got \"x\"",
                assertThrows(IllegalArgumentException.class,
                        () -> TaskDescription.of("task", "t", "w", "x").reader().positive("w", 1)).getMessage());
        DescriptionReader r = d.reader();
        r.integer("n", 1, 100);
        r.string("w");
        r.string("c");
        assertEquals("task description (task=t): unknown key typo; the keys of this task are task, n, w, c",
                assertThrows(IllegalArgumentException.class, r::finish).getMessage());
    }
}
