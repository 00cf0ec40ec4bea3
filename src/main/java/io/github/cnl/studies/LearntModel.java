package io.github.cnl.studies;

import java.io.IOException;
import java.nio.file.Path;

/**
 * The model an episode learnt, as {@code cnl run --save-model} saves it: a learner with its arm, or a
 * reacher with its task ({@link ExploitationMethod#runSaving}).
 */
@FunctionalInterface
public interface LearntModel {

    /**
     * Writes the model's file.
     *
     * @param file the file, replaced
     * @throws IOException if it cannot be written
     */
    void write(Path file) throws IOException;
}
