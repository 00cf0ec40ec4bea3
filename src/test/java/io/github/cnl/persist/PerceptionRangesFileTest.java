package io.github.cnl.persist;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Fixed perception ranges are saved in the configuration of a learner file and loaded back. */
class PerceptionRangesFileTest {

    @TempDir
    Path dir;

    private static LearnerConfig config(boolean fixed) {
        LearnerConfig.Builder b = LearnerConfig.builder().perceptions(Situations.PERCEPTIONS).errorMargin(0.2)
                .precisionRange(0.1).neighborhoodMultiplier(3).seed(55L);
        if (fixed) {
            b.perceptionRanges(new double[] {-1, -2, 0}, new double[] {1, 2, 0.5});
        }
        return b.build();
    }

    @Test
    void fixedRanges_roundTrip_andTheLoadedLearnerContinuesExactly() throws IOException {
        ContextLearner original = new ContextLearner(config(true));
        ContextLearner saved = new ContextLearner(config(true));
        new Situations(3).teach(original, 300);
        new Situations(3).teach(saved, 300);
        Path file = dir.resolve("fixed.json");
        LearnerFile.save(saved, file);
        Map<String, Object> ranges = JsonEdit.object(JsonEdit.object(JsonEdit.object(JsonEdit.load(file), "learner"),
                "config"), "perceptionRanges");
        assertEquals(List.of("min", "max"), List.copyOf(ranges.keySet()));
        ContextLearner loaded = LearnerFile.load(file);
        assertEquals(original.config(), loaded.config());
        assertArrayEquals(new double[] {-1, -2, 0}, loaded.config().perceptionRanges().min());
        assertArrayEquals(new double[] {1, 2, 0.5}, loaded.config().perceptionRanges().max());
        new Situations(4).teach(original, 300);
        new Situations(4).teach(loaded, 300);
        assertEquals(original.snapshot(), loaded.snapshot());
    }

    @Test
    void observedRanges_writeNoField_soFilesStayAsBefore_andLoadWithoutRanges() throws IOException {
        ContextLearner learner = new ContextLearner(config(false));
        new Situations(3).teach(learner, 50);
        Path file = dir.resolve("observed.json");
        LearnerFile.save(learner, file);
        assertFalse(Files.readString(file).contains("perceptionRanges"));
        assertNull(LearnerFile.load(file).config().perceptionRanges());
    }

    @Test
    void damagedRanges_areRefused_namingTheField() throws IOException {
        ContextLearner learner = new ContextLearner(config(true));
        new Situations(3).teach(learner, 50);
        Path file = dir.resolve("damaged.json");
        LearnerFile.save(learner, file);
        Map<String, Object> root = JsonEdit.load(file);
        Map<String, Object> ranges = JsonEdit.object(JsonEdit.object(JsonEdit.object(root, "learner"), "config"),
                "perceptionRanges");
        JsonEdit.array(ranges, "max").set(1, JsonEdit.number("-5.0"));
        JsonEdit.save(root, file);
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> LearnerFile.load(file));
        assertTrue(e.getMessage().contains("perceptionRanges") && e.getMessage().contains("perception 1"),
                e.getMessage());
    }
}
