# Used by check_script_cli.py: writes a file, then fails on line 6 with a Python error.
import sys
with open(sys.argv[1], "w") as f:
    f.write("written before the error\n")
x = {"a": 1}
print(x["missing"])
