# openapi-python-client configuration for clients/python (scripts/client.sh).
project_name_override: baxter-kinematics-client
package_name_override: baxter_kinematics_client
