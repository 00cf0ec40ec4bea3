package io.github.cnl.persist;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.logging.Handler;
import java.util.logging.Level;
import java.util.logging.LogRecord;
import java.util.logging.Logger;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Files of version 1, written by cnl before learners had several outputs and files a checksum,
 * still load, as learners of one output. {@code learner-v1.json} was saved by that version after
 * {@link #recipe()}; the learner the same recipe gives today must be the one the file holds.
 */
class LearnerFileVersion1Test {

    @TempDir
    Path dir;

    private static Path committed() throws URISyntaxException {
        return Path.of(LearnerFileVersion1Test.class.getResource("learner-v1.json").toURI());
    }

    /** What was learnt before the committed file was saved. */
    private static ContextLearner recipe() {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(3).errorMargin(0.2)
                .precisionRange(0.1).neighborhoodMultiplier(3).seed(1234L).build());
        new Situations(7).teach(learner, 80);
        return learner;
    }

    @Test
    void committedVersion1File_loadsAsTheLearnerOfOneOutputItHolds() throws Exception {
        assertTrue(Files.readString(committed()).contains("\"version\" : 1,"));
        ContextLearner loaded = LearnerFile.load(committed());
        ContextLearner again = recipe();
        assertEquals(1, loaded.outputs());
        assertEquals(again.config(), loaded.config());
        assertEquals(again.snapshot(), loaded.snapshot());
        assertArrayEquals(again.exportState().randomState(), loaded.exportState().randomState());
        assertEquals(again.exportState().oracleMin(), loaded.exportState().oracleMin());
        assertTrue(loaded.statistics().extensions() > 0 && loaded.statistics().endogenousKept() > 0);
        new Situations(8).teach(again, 200);
        new Situations(8).teach(loaded, 200);
        assertEquals(again.snapshot(), loaded.snapshot(), "the loaded learner continues as the original");
    }

    @Test
    void version1File_loadsWithAWarningThatItCannotBeVerified() throws Exception {
        Logger logger = Logger.getLogger(LearnerFile.class.getName());
        List<LogRecord> records = new ArrayList<>();
        Handler handler = new Handler() {
            @Override
            public void publish(LogRecord record) {
                records.add(record);
            }

            @Override
            public void flush() {
            }

            @Override
            public void close() {
            }
        };
        logger.addHandler(handler);
        try {
            LearnerFile.read(committed());
        } finally {
            logger.removeHandler(handler);
        }
        assertEquals(1, records.size());
        assertEquals(Level.WARNING, records.get(0).getLevel());
        String message = java.text.MessageFormat.format(records.get(0).getMessage(), records.get(0).getParameters());
        assertTrue(message.startsWith(committed() + " is a learner file of version 1, which carries no checksum"),
                message);
    }

    @Test
    void version1File_savedAgain_isVersion2WithTheSameLearner() throws Exception {
        ContextLearner loaded = LearnerFile.load(committed());
        Path file = dir.resolve("v2.json");
        LearnerFile.save(loaded, file);
        assertTrue(Files.readString(file).contains("\"version\" : 2,"));
        assertEquals(loaded.snapshot(), LearnerFile.load(file).snapshot());
    }

    @Test
    void version1File_withFieldsOfVersion2_isRefused() throws Exception {
        Map<String, Object> root = JsonEdit.load(committed());
        root.put("checksum", "sha256:0");
        Path bad = dir.resolve("bad.json");
        JsonEdit.saveUnsealed(root, bad);
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class, () -> LearnerFile.read(bad));
        assertEquals(Reason.CORRUPTED, e.reason());
        assertTrue(e.getMessage().endsWith("unknown field checksum"), e.getMessage());
    }

    @Test
    void version1File_ofAnotherNumberOfPerceptions_isRefused() throws IOException, URISyntaxException {
        InvalidLearnerFileException e = assertThrows(InvalidLearnerFileException.class,
                () -> LearnerFile.read(committed(), 2));
        assertEquals(Reason.WRONG_PERCEPTIONS, e.reason());
    }
}
