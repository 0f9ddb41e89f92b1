#!/usr/bin/python3
# Lists the actions of a RenderDoc capture as RenderDoc's event browser shows them: one
# line per action, "DEPTH<TAB>NAME", debug-label regions as parents of what they hold. Uses
# RenderDoc's own Python module (Debian: python3-renderdoc), which replays the capture
# headless on the local Vulkan driver (lavapipe here).
#
#   /usr/bin/python3 conformance/renderdoc/actions.py CAPTURE.rdc
import sys

import renderdoc as rd


def main(path):
    rd.InitialiseReplay(rd.GlobalEnvironment(), [])
    cap = rd.OpenCaptureFile()
    result = cap.OpenFile(path, "", None)
    if result != rd.ResultCode.Succeeded:
        sys.exit("%s: RenderDoc cannot open it: %s" % (path, result))
    if cap.LocalReplaySupport() != rd.ReplaySupport.Supported:
        sys.exit("%s: this machine cannot replay it" % path)
    result, controller = cap.OpenCapture(rd.ReplayOptions(), None)
    if result != rd.ResultCode.Succeeded:
        sys.exit("%s: replay failed: %s" % (path, result))
    structured = controller.GetStructuredFile()

    def walk(actions, depth):
        for a in actions:
            name = a.GetName(structured)
            if not name.startswith("vkCmdEndDebugUtilsLabelEXT"):
                print("%d\t%s" % (depth, name))
            walk(a.children, depth + 1)

    walk(controller.GetRootActions(), 0)
    controller.Shutdown()
    cap.Shutdown()
    rd.ShutdownReplay()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: actions.py CAPTURE.rdc")
    main(sys.argv[1])
