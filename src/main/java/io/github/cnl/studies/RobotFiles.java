package io.github.cnl.studies;

import io.github.cnl.experiment.FileErrors;
import io.github.cnl.tasks.chain.ChainTask;
import io.github.cnl.tasks.chain.UrdfRobot;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The robot a user names with {@code --urdf NAME|PATH} and {@code --tip LINK}: a bundled robot by its
 * name, else a URDF file read from that path, as the chain task from its root to the tip link. Every
 * refusal is one line that names the option.
 */
public final class RobotFiles {

    private RobotFiles() {
    }

    /**
     * {@return the chain task of the robot}
     *
     * @param urdf a bundled robot's name ({@link UrdfRobot#BUNDLED}) or a URDF file's path; empty or
     *     null for none, which is refused
     * @param tip the tip link, empty or null for the robot's single leaf
     * @throws IllegalArgumentException naming {@code --urdf} if there is no robot, the file cannot be
     *     read, or the description is refused (an unsupported joint, a tree without a tip, a malformed
     *     element), the message of the URDF reader after the file's name
     */
    public static ChainTask chainTask(String urdf, String tip) {
        String link = tip == null || tip.isEmpty() ? null : tip;
        if (urdf == null || urdf.isEmpty()) {
            throw new IllegalArgumentException("--task urdf needs --urdf NAME|PATH (a bundled robot: "
                    + String.join(", ", UrdfRobot.BUNDLED) + ", or a URDF file)");
        }
        if (UrdfRobot.BUNDLED.contains(urdf)) {
            return ChainTask.bundled(urdf, link);
        }
        Path file = Path.of(urdf);
        String text;
        try {
            text = Files.readString(file);
        } catch (IOException e) {
            throw new IllegalArgumentException(FileErrors.unreadable("--urdf", file, e)
                    + " (nor is it a bundled robot: " + String.join(", ", UrdfRobot.BUNDLED) + ")", e);
        }
        try {
            return ChainTask.fromUrdf(text, link);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("--urdf " + file + ": " + e.getMessage(), e);
        }
    }
}
