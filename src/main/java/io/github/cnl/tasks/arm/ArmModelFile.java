package io.github.cnl.tasks.arm;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.persist.InvalidLearnerFileException.Reason;
import io.github.cnl.persist.LearnerFile;
import io.github.cnl.tasks.TaskDescription;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;

/**
 * Saves and loads an {@link ArmModel} as ONE learner file (version 2): the learner, and in the
 * file's {@code task} entries the arm task's description ({@link ArmTask#description()}: planar or
 * spatial, joints, arm length, angle unit, and for the planar arm the goal sampling).
 */
public final class ArmModelFile {

    private ArmModelFile() {
    }

    /**
     * Saves a learner with the arm task it was trained on, atomically, as one file.
     *
     * @param model the file to write; its directory must exist
     * @param armModel the learner and its task
     * @throws IOException if the file cannot be written; a previous file is then unchanged
     */
    public static void write(Path model, ArmModel armModel) throws IOException {
        notNull(model, "model");
        notNull(armModel, "armModel");
        LearnerFile.write(new LearnerFile.Contents(armModel.learner().exportState(),
                armModel.task().description().entries(), Map.of(), Map.of()), model);
    }

    /**
     * Loads a model saved by {@link #write}.
     *
     * @param model the model file
     * @return the restored learner, which continues exactly as the saved one would have, and its task
     * @throws InvalidLearnerFileException if the file is refused; with
     *     {@link InvalidLearnerFileException.Reason#WRONG_TASK} if it describes no arm task (a
     *     learner alone, or a model of another task); the message names the file and what it lacks
     * @throws java.nio.file.NoSuchFileException if the model file does not exist
     * @throws IOException if a file cannot be read
     */
    public static ArmModel read(Path model) throws IOException {
        notNull(model, "model");
        return of(model, LearnerFile.readContents(model));
    }

    /**
     * The arm model a learner file's contents hold.
     *
     * @param model the file the contents were read from, for messages
     * @param contents what it holds
     * @return the learner and its arm task
     * @throws InvalidLearnerFileException with {@link InvalidLearnerFileException.Reason#WRONG_KIND}
     *     if the file holds another kind of content than a learner (a saved reacher), with
     *     {@link InvalidLearnerFileException.Reason#WRONG_TASK} if the contents describe no arm task, or {@code CORRUPTED} if the description or the
     *     learner is malformed or they do not fit
     */
    public static ArmModel of(Path model, LearnerFile.Contents contents) throws InvalidLearnerFileException {
        notNull(model, "model");
        notNull(contents, "contents");
        contents.requireKind(model, LearnerFile.LEARNER, "an arm model");
        if (contents.task().isEmpty()) {
            throw new InvalidLearnerFileException(Reason.WRONG_TASK, model + " holds a learner but no task"
                    + " description, so not the arm it learnt; save the model with 'cnl run --save-model'"
                    + " or ArmModelFile.write", null);
        }
        ArmTask task;
        try {
            TaskDescription description = new TaskDescription(contents.task());
            String kind = description.task();
            if (!ArmTask.PLANAR.equals(kind) && !ArmTask.SPATIAL.equals(kind)) {
                throw new InvalidLearnerFileException(Reason.WRONG_TASK, model + " is a model of task \"" + kind
                        + "\", not of an arm (" + ArmTask.PLANAR + " or " + ArmTask.SPATIAL + ")", null);
            }
            task = ArmTask.fromDescription(description);
        } catch (IllegalArgumentException e) {
            throw new InvalidLearnerFileException(Reason.CORRUPTED, model + " has a malformed task description: "
                    + e.getMessage(), e);
        }
        return model(model, contents, task);
    }

    private static ArmModel model(Path model, LearnerFile.Contents contents, ArmTask task)
            throws InvalidLearnerFileException {
        try {
            return new ArmModel(ContextLearner.fromState(contents.learner()), task);
        } catch (IllegalArgumentException e) {
            throw new InvalidLearnerFileException(Reason.CORRUPTED, model + " is corrupted: " + e.getMessage(), e);
        }
    }

    private static <T> T notNull(T value, String name) {
        if (value == null) {
            throw new IllegalArgumentException(name + " must not be null");
        }
        return value;
    }
}
