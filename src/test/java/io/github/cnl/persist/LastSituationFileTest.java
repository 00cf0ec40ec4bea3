package io.github.cnl.persist;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A learner file keeps the last situation learnt, which the original implementation's
 * exploitation reads, and a file without it loads as a learner that holds none.
 */
class LastSituationFileTest {

    @TempDir
    Path dir;

    private static ContextLearner taught() {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(Situations.PERCEPTIONS)
                .errorMargin(0.2).precisionRange(0.1).seed(77).build());
        new Situations(3).teach(learner, 300);
        return learner;
    }

    @Test
    void saveAndLoad_keepsTheLastSituation_soTheOriginalAnswersAlike() throws Exception {
        ContextLearner learner = taught();
        Path file = dir.resolve("learner.json");
        LearnerFile.save(learner, file);
        assertTrue(Files.readString(file).contains("\"lastPerceptions\""));
        ContextLearner loaded = LearnerFile.load(file);
        assertArrayEquals(learner.lastPerceptions(), loaded.lastPerceptions());
        Situations queries = new Situations(8);
        for (int k = 0; k < 100; k++) {
            double[] p = queries.nextPoint();
            int[] given = {0, 1};
            double[] values = {p[0], p[1]};
            assertEquals(learner.exploitAsOriginal(given, values), loaded.exploitAsOriginal(given, values));
        }
    }

    @Test
    void aLearnerThatLearntNothing_writesNoLastSituation() throws Exception {
        Path file = dir.resolve("empty.json");
        LearnerFile.save(new ContextLearner(LearnerConfig.builder().perceptions(2).build()), file);
        assertFalse(Files.readString(file).contains("lastPerceptions"));
        assertEquals(0, LearnerFile.load(file).lastPerceptions().length);
    }
}
